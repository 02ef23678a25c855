// Text put into SVG or HTML markup (the drawings, the plots, report.html): its markup
// characters escaped, so that no text from an input or a report can add markup of its own.
#pragma once

#include <string>

namespace regrasp {

/// `text` with &, < and > escaped; with `quotes`, " too (for an attribute's value).
inline std::string markup_escaped(const std::string& text, bool quotes = false) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '"' && quotes)
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

}  // namespace regrasp
