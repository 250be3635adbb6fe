// A fast tokenizer over a whole text file held in memory, shared by the mesh
// file readers (internal to mesh/).
//
// Tokens are maximal runs of non-whitespace characters. The reader counts
// lines as it skips whitespace, so every error names the file and the line
// of the offending token: `FILE:LINE: expected 4 vertex indices, got "abc"`.
// Numbers are parsed with std::from_chars (no locale, no iostream), and a
// token must be consumed whole ("1.5x" is not a number).
#pragma once

#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>

#include "mesh/core/error.h"

namespace tetopt {

/// Reads a whole file into a string. Throws Error naming the file if it
/// cannot be opened or read.
std::string ReadFileText(const std::string& path);

/// ASCII case-insensitive equality, for keywords.
inline bool EqualsIgnoreCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    char x = a[i], y = b[i];
    if (x >= 'A' && x <= 'Z') x = static_cast<char>(x - 'A' + 'a');
    if (y >= 'A' && y <= 'Z') y = static_cast<char>(y - 'A' + 'a');
    if (x != y) return false;
  }
  return true;
}

/// True if the token starts like a number (digit, sign or decimal point).
inline bool LooksNumeric(std::string_view t) {
  if (t.empty()) return false;
  const char c = t[0];
  return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.';
}

class TextReader {
 public:
  /// `text` must outlive the reader. `first_line` is the line number of the
  /// first character of `text` (for readers of a part of a file).
  TextReader(std::string path, std::string_view text, int first_line = 1)
      : path_(std::move(path)), text_(text), line_(first_line), token_line_(first_line) {}

  /// Characters from `c` to the end of the line are ignored.
  void SetCommentChar(char c) { comment_ = static_cast<unsigned char>(c); }

  const std::string& Path() const { return path_; }
  /// Line of the last token read (or of the position, before any token).
  int Line() const { return token_line_; }
  /// Bytes not yet consumed.
  std::size_t Remaining() const { return text_.size() - pos_; }

  /// True when only whitespace and comments are left.
  bool AtEnd() {
    SkipSpace();
    return pos_ == text_.size();
  }

  /// True when no token is left on the current line.
  bool AtLineEnd() {
    SkipBlanks();
    return pos_ == text_.size() || text_[pos_] == '\n' || text_[pos_] == '\r';
  }

  /// Skips the rest of the current line, including its newline.
  void SkipLine() {
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    if (pos_ < text_.size()) {
      ++pos_;
      ++line_;
    }
  }

  /// The rest of the current line, raw (without the newline and any '\r');
  /// moves to the start of the next line.
  std::string_view RestOfLine() {
    token_line_ = line_;
    const std::size_t begin = pos_;
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    std::size_t end = pos_;
    while (end > begin && text_[end - 1] == '\r') --end;
    if (pos_ < text_.size()) {
      ++pos_;
      ++line_;
    }
    return text_.substr(begin, end - begin);
  }

  /// The next token, without consuming it; empty at the end of the text.
  std::string_view PeekToken() {
    SkipSpace();
    std::size_t end = pos_;
    while (end < text_.size() && !IsSpace(text_[end]) && !IsComment(text_[end])) ++end;
    return text_.substr(pos_, end - pos_);
  }

  /// The next token. `what` describes what was expected, for the error
  /// raised at the end of the text.
  std::string_view Token(std::string_view what) {
    std::string_view t = PeekToken();
    token_line_ = line_;
    if (t.empty()) Fail("unexpected end of file, expected " + std::string(what));
    pos_ += t.size();
    return t;
  }

  /// The next token as a 64-bit integer.
  std::int64_t Int64(std::string_view what) {
    const std::string_view t = Token(what);
    std::int64_t value = 0;
    const char* begin = t.data() + (t.size() > 1 && t[0] == '+');
    const auto [ptr, ec] = std::from_chars(begin, t.data() + t.size(), value);
    if (ec == std::errc::result_out_of_range) Fail("integer out of range: " + Quote(t));
    if (ec != std::errc() || ptr != t.data() + t.size()) Fail(Expected(what, t));
    return value;
  }

  /// The next token as an int in [lo, hi].
  int Int(std::string_view what, std::int64_t lo = INT32_MIN, std::int64_t hi = INT32_MAX) {
    const std::int64_t v = Int64(what);
    if (v < lo || v > hi)
      Fail(std::string(what) + " " + std::to_string(v) + " out of range [" + std::to_string(lo) +
           ", " + std::to_string(hi) + "]");
    return static_cast<int>(v);
  }

  /// The next token as a double (may be NaN or infinite).
  double Double(std::string_view what) {
    const std::string_view t = Token(what);
    double value = 0;
    const char* begin = t.data() + (t.size() > 1 && t[0] == '+');
    const auto [ptr, ec] = std::from_chars(begin, t.data() + t.size(), value);
    if (ec == std::errc::result_out_of_range) Fail("number out of range: " + Quote(t));
    if (ec != std::errc() || ptr != t.data() + t.size()) Fail(Expected(what, t));
    return value;
  }

  /// The next token as a finite coordinate.
  double Coordinate(std::string_view what) {
    const double v = Double(what);
    if (!std::isfinite(v)) Fail("non-finite coordinate " + Quote(LastToken()));
    return v;
  }

  /// The next token as a vertex index numbered from `base` (0 or 1) among
  /// `count` vertices; returns it 0-based. `what` is e.g. "4 vertex indices".
  std::int32_t VertexIndex(std::string_view what, std::int64_t count, int base) {
    const std::int64_t v = Int64(what);
    if (v < base || v >= count + base)
      Fail("vertex index " + std::to_string(v) + " out of range [" + std::to_string(base) + ", " +
           std::to_string(count + base - 1) + "]");
    return static_cast<std::int32_t>(v - base);
  }

  /// Reads a count of items and checks it against the bytes left, before
  /// anything is allocated: each item needs at least `tokens_per_item`
  /// tokens, and each token at least one character and one separator.
  int Count(std::string_view what, std::int64_t tokens_per_item) {
    const std::int64_t n = Int64("number of " + std::string(what));
    if (n < 0) Fail("negative number of " + std::string(what) + ": " + std::to_string(n));
    CheckFits(n, tokens_per_item, what);
    return static_cast<int>(n);
  }

  /// Fails if `n` items of `tokens_per_item` tokens cannot fit in the bytes
  /// left, or if n does not fit a 32-bit index.
  void CheckFits(std::int64_t n, std::int64_t tokens_per_item, std::string_view what) {
    const std::int64_t max_items =
        static_cast<std::int64_t>(Remaining() + 1) / (2 * (tokens_per_item > 0 ? tokens_per_item : 1));
    if (n > max_items)
      Fail("header claims " + std::to_string(n) + " " + std::string(what) + " but only " +
           std::to_string(Remaining()) + " bytes follow (truncated file or wrong count)");
    if (n > INT32_MAX) Fail("too many " + std::string(what) + ": " + std::to_string(n));
  }

  /// Throws Error("PATH:LINE: message").
  [[noreturn]] void Fail(const std::string& message) const {
    throw Error(path_ + ":" + std::to_string(token_line_) + ": " + message);
  }

  /// "expected WHAT, got "TOKEN"".
  static std::string Expected(std::string_view what, std::string_view got) {
    return "expected " + std::string(what) + ", got " + Quote(got);
  }

  /// The token in double quotes, shortened and with control bytes escaped.
  static std::string Quote(std::string_view t) {
    constexpr std::size_t kMaxShown = 40;
    std::string s = "\"";
    for (std::size_t i = 0; i < t.size() && i < kMaxShown; ++i) {
      const unsigned char c = static_cast<unsigned char>(t[i]);
      if (c < 0x20 || c >= 0x7f) {
        static constexpr char kHex[] = "0123456789abcdef";
        s += "\\x";
        s += kHex[c >> 4];
        s += kHex[c & 15];
      } else {
        s += static_cast<char>(c);
      }
    }
    if (t.size() > kMaxShown) s += "...";
    return s + "\"";
  }

 private:
  static bool IsSpace(char c) {
    return c == ' ' || c == '\n' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
  }

  bool IsComment(char c) const { return static_cast<unsigned char>(c) == comment_; }

  std::string_view LastToken() const {
    std::size_t begin = pos_;
    while (begin > 0 && !IsSpace(text_[begin - 1])) --begin;
    return text_.substr(begin, pos_ - begin);
  }

  // Skips whitespace (counting newlines) and comments.
  void SkipSpace() {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == '\n') {
        ++line_;
        ++pos_;
      } else if (IsSpace(c)) {
        ++pos_;
      } else if (IsComment(c)) {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
      } else {
        break;
      }
    }
  }

  // Skips spaces, tabs and a comment, but not the newline.
  void SkipBlanks() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t' ||
                                   text_[pos_] == '\f' || text_[pos_] == '\v'))
      ++pos_;
    if (pos_ < text_.size() && IsComment(text_[pos_]))
      while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  }

  std::string path_;
  std::string_view text_;
  std::size_t pos_ = 0;
  int line_;        // line of pos_
  int token_line_;  // line of the last token
  int comment_ = -1;  // comment character, or -1 for none
};

}  // namespace tetopt
