#include "mesh/io/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <random>
#include <utility>

#include "mesh/core/error.h"

namespace tetopt {
namespace {

// A file written under a temporary name in the target's directory, renamed
// into place by Commit(); removed on destruction if not committed.
class TempFile {
 public:
  explicit TempFile(std::string target) : target_(std::move(target)) {
    const std::filesystem::path t(target_);
    const std::filesystem::path dir = t.parent_path();
    std::random_device rd;
    for (int attempt = 0; attempt < 16 && fd_ < 0; ++attempt) {
      char suffix[32];
      std::snprintf(suffix, sizeof suffix, ".%08x%08x.tmp", rd(), rd());
      std::string name = ".";
      name += t.filename().string();
      name += suffix;
      temp_ = (dir / name).string();
      fd_ = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
      if (fd_ < 0 && errno != EEXIST) break;
    }
    if (fd_ < 0) throw Error(target_ + ": cannot create a temporary file: " + std::strerror(errno));
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  ~TempFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!committed_) ::unlink(temp_.c_str());
  }

  // Writes all of `data` and flushes it to the disk.
  void Write(std::string_view data) {
    std::size_t done = 0;
    while (done < data.size()) {
      const ssize_t n = ::write(fd_, data.data() + done, data.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) throw Error(target_ + ": write failed: " + std::strerror(errno));
      done += static_cast<std::size_t>(n);
    }
    if (::fsync(fd_) != 0 && errno != EINVAL && errno != EROFS)
      throw Error(target_ + ": fsync failed: " + std::strerror(errno));
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) throw Error(target_ + ": close failed: " + std::strerror(errno));
  }

  void Commit() {
    if (std::rename(temp_.c_str(), target_.c_str()) != 0)
      throw Error(target_ + ": cannot rename the temporary file into place: " + std::strerror(errno));
    committed_ = true;
  }

 private:
  std::string target_, temp_;
  int fd_ = -1;
  bool committed_ = false;
};


}  // namespace

void WriteFilesAtomically(std::span<const std::string> paths, std::span<const std::string_view> contents) {
  if (paths.size() != contents.size()) throw Error("WriteFilesAtomically: paths and contents differ in number");
  std::vector<std::unique_ptr<TempFile>> temps;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    temps.push_back(std::make_unique<TempFile>(paths[i]));
    temps.back()->Write(contents[i]);
  }
  for (auto& t : temps) t->Commit();
}

void WriteFileAtomically(const std::string& path, std::string_view content) {
  const std::string paths[] = {path};
  const std::string_view contents[] = {content};
  WriteFilesAtomically(paths, contents);
}

}  // namespace tetopt
