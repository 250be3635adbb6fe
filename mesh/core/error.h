// The one exception type tetopt throws, at I/O and API boundaries only.
// Inner loops never throw; they return result enums.
#pragma once

#include <stdexcept>
#include <string>

namespace tetopt {

/// A user-facing error. what() is one line: it names the file and the line,
/// or the element, that caused it.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace tetopt
