#pragma once
// Text for XML and HTML documents (the SVG plots, the suite page, the JUnit file):
// one escaper, so every page and file handles the same characters the same way.

#include <string>
#include <string_view>

namespace handjog::render {

// Escapes & < > " ' for XML (and HTML5) text and attribute values, and drops the
// control characters XML 1.0 cannot hold (all below 0x20 but tab, newline, return).
inline std::string XmlEscape(std::string_view s) {
  std::string o;
  o.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      case '\'': o += "&apos;"; break;
      default:
        if (static_cast<unsigned char>(c) >= 0x20 || c == '\t' || c == '\n' || c == '\r') o += c;
    }
  }
  return o;
}

}  // namespace handjog::render
