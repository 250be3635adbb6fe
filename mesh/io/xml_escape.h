// Escaping of text for XML and HTML output (SVG pictures, the study's HTML
// report, VTU attribute values).
#pragma once

#include <string>
#include <string_view>

namespace tetopt {

/// `s` with &, <, > and " replaced by their character entities, so that it
/// can stand in element text or a double-quoted attribute.
inline std::string XmlEscape(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (const char c : s) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace tetopt
