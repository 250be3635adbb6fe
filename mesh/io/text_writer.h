// Appends numbers and text to an in-memory buffer for the mesh file writers
// (internal to mesh/). Doubles are written with std::to_chars in the
// shortest form that reads back to the same bits, so text round trips are
// exact.
#pragma once

#include <charconv>
#include <cstdint>
#include <string>
#include <string_view>

namespace tetopt {

class TextWriter {
 public:
  TextWriter& operator<<(std::string_view s) {
    // insert, not append: GCC 12 gives a false -Wrestrict warning for an
    // inlined append of a string literal.
    out_.insert(out_.end(), s.begin(), s.end());
    return *this;
  }
  TextWriter& operator<<(char c) {
    out_.push_back(c);
    return *this;
  }
  TextWriter& operator<<(std::int64_t v) { return Append(v); }
  TextWriter& operator<<(int v) { return Append(v); }
  TextWriter& operator<<(std::size_t v) { return Append(v); }
  /// Shortest round-trip representation.
  TextWriter& operator<<(double v) { return Append(v); }

  void Reserve(std::size_t bytes) { out_.reserve(bytes); }
  std::string Take() { return std::move(out_); }

 private:
  template <typename T>
  TextWriter& Append(T v) {
    char buf[32];
    const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
    out_.append(buf, ptr);
    return *this;
  }

  std::string out_;
};

}  // namespace tetopt
