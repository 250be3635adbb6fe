// Atomic file output: each file is written under a temporary name in its
// target's directory, flushed to disk, then renamed into place, so readers
// never see a partial file and a failed write leaves nothing behind.
#pragma once

#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace tetopt {

/// Writes content to path atomically. Throws tetopt::Error naming the path.
void WriteFileAtomically(const std::string& path, std::string_view content);

/// Writes contents[i] to paths[i]: all temporary files are written first and
/// renamed only when every write succeeded, so a failure leaves no new file.
void WriteFilesAtomically(std::span<const std::string> paths, std::span<const std::string_view> contents);

/// Convenience overload for brace lists.
inline void WriteFilesAtomically(std::initializer_list<std::string> paths,
                                 std::initializer_list<std::string_view> contents) {
  const std::vector<std::string> p(paths);
  const std::vector<std::string_view> c(contents);
  WriteFilesAtomically(std::span<const std::string>(p), std::span<const std::string_view>(c));
}

}  // namespace tetopt
