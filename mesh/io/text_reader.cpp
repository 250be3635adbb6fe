#include "mesh/io/text_reader.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace tetopt {

std::string ReadFileText(const std::string& path) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (std::filesystem::is_directory(status)) throw Error(path + ": cannot open: is a directory");
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw Error(path + ": cannot open: " + std::strerror(errno));
  // Read straight into the string, sized from the file when it is regular.
  std::string text;
  if (std::filesystem::is_regular_file(status)) {
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (!ec) text.resize(static_cast<std::size_t>(size));
  }
  std::size_t used = std::fread(text.data(), 1, text.size(), f);
  text.resize(used);
  char buf[1 << 16];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) text.append(buf, n);  // grew meanwhile
  const bool failed = std::ferror(f);
  std::fclose(f);
  if (failed) throw Error(path + ": read error");
  return text;
}

}  // namespace tetopt
