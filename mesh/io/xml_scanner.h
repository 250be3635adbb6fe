// A small tolerant XML tag scanner for the VTU reader (internal to mesh/).
//
// It yields start, end and empty-element tags with their attributes and
// line numbers, and the character data between tags. Declarations,
// processing instructions and comments are skipped; entity references in
// attribute values are not decoded (the attributes VTU readers need are
// plain words and numbers). It does not check that tags nest: the caller
// does what it needs of that.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "mesh/core/error.h"

namespace tetopt {

struct XmlTag {
  enum class Kind { kStart, kEnd, kEmpty };
  Kind kind = Kind::kStart;
  std::string_view name;
  std::vector<std::pair<std::string_view, std::string_view>> attributes;
  int line = 0;

  /// The value of attribute `key`, or `fallback` if it is absent.
  std::string_view Attribute(std::string_view key, std::string_view fallback = {}) const {
    for (const auto& [k, v] : attributes)
      if (k == key) return v;
    return fallback;
  }
};

class XmlScanner {
 public:
  XmlScanner(std::string path, std::string_view text) : path_(std::move(path)), text_(text) {}

  /// Reads the next tag into `tag`; false at the end of the text. The
  /// character data before it is Text(), starting on line TextLine().
  bool Next(XmlTag& tag) {
    for (;;) {
      text_begin_ = pos_;
      text_line_ = line_;
      while (pos_ < text_.size() && text_[pos_] != '<') Advance();
      text_end_ = pos_;
      if (pos_ == text_.size()) return false;
      const std::string_view rest = text_.substr(pos_);
      if (rest.substr(0, 4) == "<!--") {
        SkipPast("-->");
      } else if (rest.substr(0, 9) == "<![CDATA[") {
        Fail(line_, "CDATA sections are not supported");
      } else if (rest.substr(0, 2) == "<?" || rest.substr(0, 2) == "<!") {
        SkipPast(">");
      } else {
        ReadTag(tag);
        return true;
      }
    }
  }

  std::string_view Text() const { return text_.substr(text_begin_, text_end_ - text_begin_); }
  int TextLine() const { return text_line_; }

  [[noreturn]] void Fail(int line, const std::string& message) const {
    throw Error(path_ + ":" + std::to_string(line) + ": " + message);
  }

 private:
  static bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
  static bool IsNameChar(char c) { return !IsSpace(c) && c != '/' && c != '>' && c != '=' && c != '<'; }

  void Advance() {
    if (text_[pos_] == '\n') ++line_;
    ++pos_;
  }
  void SkipSpace() {
    while (pos_ < text_.size() && IsSpace(text_[pos_])) Advance();
  }
  void SkipPast(std::string_view end) {
    const int start = line_;
    while (pos_ < text_.size() && text_.substr(pos_, end.size()) != end) Advance();
    if (pos_ == text_.size()) Fail(start, "unterminated XML markup, expected \"" + std::string(end) + "\"");
    pos_ += end.size();
  }
  std::string_view Name() {
    const std::size_t begin = pos_;
    while (pos_ < text_.size() && IsNameChar(text_[pos_])) Advance();
    return text_.substr(begin, pos_ - begin);
  }

  void ReadTag(XmlTag& tag) {
    tag.line = line_;
    tag.attributes.clear();
    Advance();  // '<'
    tag.kind = XmlTag::Kind::kStart;
    if (pos_ < text_.size() && text_[pos_] == '/') {
      tag.kind = XmlTag::Kind::kEnd;
      Advance();
    }
    tag.name = Name();
    if (tag.name.empty()) Fail(tag.line, "malformed XML tag");
    for (;;) {
      SkipSpace();
      if (pos_ == text_.size()) Fail(tag.line, "unterminated XML tag <" + std::string(tag.name) + ">");
      const char c = text_[pos_];
      if (c == '>') {
        Advance();
        return;
      }
      if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '>') {
        tag.kind = XmlTag::Kind::kEmpty;
        Advance();
        Advance();
        return;
      }
      const std::string_view key = Name();
      if (key.empty()) Fail(line_, "malformed XML attribute in <" + std::string(tag.name) + ">");
      SkipSpace();
      if (pos_ == text_.size() || text_[pos_] != '=')
        Fail(line_, "attribute " + std::string(key) + " has no value");
      Advance();
      SkipSpace();
      if (pos_ == text_.size() || (text_[pos_] != '"' && text_[pos_] != '\''))
        Fail(line_, "attribute " + std::string(key) + " has an unquoted value");
      const char quote = text_[pos_];
      Advance();
      const std::size_t begin = pos_;
      while (pos_ < text_.size() && text_[pos_] != quote) Advance();
      if (pos_ == text_.size()) Fail(tag.line, "unterminated attribute value");
      tag.attributes.emplace_back(key, text_.substr(begin, pos_ - begin));
      Advance();
    }
  }

  std::string path_;
  std::string_view text_;
  std::size_t pos_ = 0;
  int line_ = 1;
  std::size_t text_begin_ = 0, text_end_ = 0;
  int text_line_ = 1;
};

}  // namespace tetopt
