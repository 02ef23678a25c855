// Markdown of the project's reports to one self-contained HTML page (report_html.hpp).
#include "regrasp/io/report_html.hpp"

#include <algorithm>
#include <cctype>
#include <sstream>

#include "regrasp/io/markup_text.hpp"

namespace regrasp {
namespace {

using Files = std::vector<std::pair<std::string, std::string>>;

// Every text is escaped, quotes too: some of it goes into attributes (links, image sources).
std::string escaped(const std::string& text) { return markup_escaped(text, true); }

// A document's section id: its file name with the dot made a dash ("comparison.md" → "comparison-md").
std::string section_id(std::string name) {
  std::replace(name.begin(), name.end(), '.', '-');
  return name;
}

class Renderer {
 public:
  Renderer(const Files& svgs, const std::vector<std::string>& sections) : svgs_(svgs), sections_(sections) {}

  std::string inline_text(const std::string& s) const {
    std::string out;
    bool strong = false, em = false;
    for (std::size_t i = 0; i < s.size();) {
      if (s[i] == '`') {
        const std::size_t close = s.find('`', i + 1);
        if (close != std::string::npos) {
          out.append("<code>").append(escaped(s.substr(i + 1, close - i - 1))).append("</code>");
          i = close + 1;
          continue;
        }
      }
      if (s.compare(i, 2, "**") == 0) {
        out += strong ? "</strong>" : "<strong>";
        strong = !strong;
        i += 2;
        continue;
      }
      // Emphasis only as the reports write it: *word…* with a closing star ahead.
      if (s[i] == '*' && (em || (i + 1 < s.size() && s[i + 1] != ' ' && s.find('*', i + 1) != std::string::npos))) {
        out += em ? "</em>" : "<em>";
        em = !em;
        ++i;
        continue;
      }
      const bool image = s.compare(i, 2, "![") == 0;
      if (image || s[i] == '[') {
        const std::size_t text_at = i + (image ? 2 : 1), close = s.find("](", text_at);
        const std::size_t end = close == std::string::npos ? close : s.find(')', close + 2);
        if (end != std::string::npos) {
          const std::string text = s.substr(text_at, close - text_at), target = s.substr(close + 2, end - close - 2);
          out += image ? image_html(text, target) : link_html(text, target);
          i = end + 1;
          continue;
        }
      }
      out += escaped(std::string(1, s[i]));
      ++i;
    }
    if (em) out += "</em>";
    if (strong) out += "</strong>";
    return out;
  }

  std::string blocks(const std::string& markdown) const {
    std::vector<std::string> lines;
    std::istringstream in(markdown);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    std::ostringstream out;
    for (std::size_t k = 0; k < lines.size();) {
      const std::string& line = lines[k];
      if (blank(line)) {
        ++k;
      } else if (line.rfind("```", 0) == 0) {
        out << "<pre><code>";
        for (++k; k < lines.size() && lines[k].rfind("```", 0) != 0; ++k) out << escaped(lines[k]) << '\n';
        out << "</code></pre>\n";
        ++k;
      } else if (const std::size_t level = line.find_first_not_of('#');
                 level >= 1 && level <= 6 && level < line.size() && line[level] == ' ') {
        out << "<h" << level << ">" << inline_text(line.substr(level + 1)) << "</h" << level << ">\n";
        ++k;
      } else if (line[0] == '|') {
        std::vector<std::string> rows;
        for (; k < lines.size() && !lines[k].empty() && lines[k][0] == '|'; ++k) rows.push_back(lines[k]);
        out << table(rows);
      } else if (line.rfind("> ", 0) == 0 || line == ">") {
        std::string text;
        for (; k < lines.size() && !lines[k].empty() && lines[k][0] == '>'; ++k)
          join(text, ' ', lines[k].substr(std::min<std::size_t>(2, lines[k].size())));
        out << "<blockquote><p>" << inline_text(text) << "</p></blockquote>\n";
      } else if (item(line)) {
        out << list(lines, k, indent(line));
      } else {
        // The first line is the paragraph's whatever it starts with ("#1", ">x" begin no block).
        std::string text = lines[k++];
        for (; k < lines.size() && !blank(lines[k]) && !starts_block(lines[k]); ++k) join(text, '\n', lines[k]);
        // A plot on its own is a figure, which a paragraph may not hold.
        const bool figure = text.rfind("![", 0) == 0 && text.back() == ')' && text.find("](") == text.rfind("](");
        out << (figure ? "" : "<p>") << inline_text(text) << (figure ? "\n" : "</p>\n");
      }
    }
    return out.str();
  }

 private:
  // (Appends rather than `"…" + text`: GCC 12 warns falsely of overlapping copies there.)
  static void join(std::string& text, char separator, const std::string& line) {
    if (!text.empty()) text += separator;
    text += line;
  }
  static bool blank(const std::string& line) { return line.find_first_not_of(" \t\r") == std::string::npos; }
  static std::size_t indent(const std::string& line) { return line.find_first_not_of(' '); }
  // "- text" or "12. text" after any indentation.
  static std::size_t item(const std::string& line) {
    const std::size_t at = indent(line);
    if (at == std::string::npos) return 0;
    if (line.compare(at, 2, "- ") == 0) return at + 2;
    std::size_t digits = at;
    while (digits < line.size() && std::isdigit(static_cast<unsigned char>(line[digits]))) ++digits;
    return digits > at && line.compare(digits, 2, ". ") == 0 ? digits + 2 : 0;
  }
  static bool ordered(const std::string& line) { return line[indent(line)] != '-'; }
  static bool starts_block(const std::string& line) {
    return line[0] == '|' || line[0] == '#' || line[0] == '>' || line.rfind("```", 0) == 0 || item(line);
  }

  // The list whose items stand at `depth` spaces, from line k on; deeper items nest in the last.
  std::string list(const std::vector<std::string>& lines, std::size_t& k, std::size_t depth) const {
    const std::string tag = ordered(lines[k]) ? "ol" : "ul";
    std::string out("<");
    out.append(tag).append(">\n");
    while (k < lines.size() && item(lines[k]) && indent(lines[k]) == depth) {
      std::string text = lines[k].substr(item(lines[k]));
      // Continuation lines: indented, not themselves items.
      for (++k; k < lines.size() && !blank(lines[k]) && !item(lines[k]) && indent(lines[k]) > depth; ++k)
        join(text, '\n', lines[k].substr(indent(lines[k])));
      out.append("<li>").append(inline_text(text));
      if (k < lines.size() && item(lines[k]) && indent(lines[k]) > depth)
        out.append("\n").append(list(lines, k, indent(lines[k])));
      out += "</li>\n";
    }
    return out.append("</").append(tag).append(">\n");
  }

  static std::vector<std::string> cells(const std::string& row) {
    std::vector<std::string> out;
    std::string cell;
    bool code = false;
    for (std::size_t i = 1; i < row.size(); ++i) {
      if (row[i] == '`') code = !code;
      if (row[i] == '|' && !code) {
        const std::size_t a = cell.find_first_not_of(' '), b = cell.find_last_not_of(' ');
        out.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
        cell.clear();
      } else {
        cell += row[i];
      }
    }
    return out;
  }

  std::string table(const std::vector<std::string>& rows) const {
    std::vector<std::string> align;
    const bool aligned = rows.size() > 1 && rows[1].find_first_not_of("|-: ") == std::string::npos;
    if (aligned)
      for (const std::string& c : cells(rows[1]))
        align.push_back(c.size() > 1 && c.back() == ':' ? (c.front() == ':' ? "center" : "right") : "");
    std::ostringstream out;
    out << "<div class=\"wide\"><table>\n";
    for (std::size_t r = 0; r < rows.size(); ++r) {
      if (aligned && r == 1) continue;
      const char* tag = aligned && r == 0 ? "th" : "td";
      out << "<tr>";
      const std::vector<std::string> row = cells(rows[r]);
      for (std::size_t c = 0; c < row.size(); ++c) {
        out << "<" << tag;
        if (c < align.size() && !align[c].empty()) out << " class=\"" << align[c] << "\"";
        out << ">" << inline_text(row[c]) << "</" << tag << ">";
      }
      out << "</tr>\n";
    }
    out << "</table></div>\n";
    return out.str();
  }

  std::string image_html(const std::string& alt, const std::string& source) const {
    for (const auto& [name, content] : svgs_) {
      if (name != source) continue;
      // Inline: the page stands alone. Only the <svg> element itself (no XML declaration).
      const std::size_t at = content.find("<svg");
      std::string out("<figure>");
      out.append(at == std::string::npos ? escaped(content) : content.substr(at)).append("<figcaption>");
      return out.append(escaped(alt)).append("</figcaption></figure>");
    }
    std::string out("<img src=\"");
    return out.append(escaped(source)).append("\" alt=\"").append(escaped(alt)).append("\">");
  }

  std::string link_html(const std::string& text, const std::string& target) const {
    const bool section = std::find(sections_.begin(), sections_.end(), target) != sections_.end();
    std::string out("<a href=\"");
    if (section) out += '#';
    out.append(section ? section_id(target) : escaped(target)).append("\">").append(inline_text(text));
    return out.append("</a>");
  }

  const Files& svgs_;
  const std::vector<std::string>& sections_;
};

}  // namespace

std::string markdown_html(const std::string& markdown, const Files& svgs, const std::vector<std::string>& sections) {
  return Renderer(svgs, sections).blocks(markdown);
}

std::string report_html(const Files& files, const std::vector<std::string>& documents) {
  std::string title = "regrasp report";
  if (const auto first = std::find_if(files.begin(), files.end(),
                                      [&](const auto& f) { return !documents.empty() && f.first == documents[0]; });
      first != files.end() && first->second.rfind("# ", 0) == 0)
    title = first->second.substr(2, first->second.find('\n') - 2);
  Files svgs;
  for (const auto& file : files)
    if (file.first.size() > 4 && file.first.compare(file.first.size() - 4, 4, ".svg") == 0) svgs.push_back(file);
  std::ostringstream out;
  out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << escaped(title)
      << "</title>\n<style>\n"
      << "body { font-family: sans-serif; max-width: 72em; margin: 2em auto; padding: 0 1em; line-height: 1.45; }\n"
      << "table { border-collapse: collapse; margin: 1em 0; font-size: 0.9em; }\n"
      // A table wider than the page (Table 4.1's 19 columns) scrolls inside its own box.
      << ".wide { overflow-x: auto; max-width: 100%; } figure svg { max-width: 100%; height: auto; }\n"
      << "th, td { border: 1px solid #bbb; padding: 0.2em 0.5em; }\n"
      << "th { background: #eee; } .right { text-align: right; } .center { text-align: center; }\n"
      << "blockquote { border-left: 4px solid #c93; margin: 1em 0; padding: 0.1em 1em; background: #fdf6e8; }\n"
      << "code { background: #f3f3f3; padding: 0 0.2em; } pre { background: #f3f3f3; padding: 0.5em; overflow-x: auto; "
         "}\n"
      << "figure { margin: 1em 0; } figcaption { font-size: 0.9em; color: #555; }\n"
      << "section + section { border-top: 2px solid #ddd; margin-top: 2em; }\n"
      << "</style>\n</head>\n<body>\n";
  if (documents.size() > 1) {
    out << "<nav><p>";
    for (std::size_t k = 0; k < documents.size(); ++k)
      out << (k ? " · " : "") << "<a href=\"#" << section_id(documents[k]) << "\">" << escaped(documents[k]) << "</a>";
    out << "</p></nav>\n";
  }
  for (const std::string& name : documents) {
    const auto it = std::find_if(files.begin(), files.end(), [&](const auto& f) { return f.first == name; });
    if (it == files.end()) continue;
    out << "<section id=\"" << section_id(name) << "\">\n"
        << markdown_html(it->second, svgs, documents) << "</section>\n";
  }
  out << "</body>\n</html>\n";
  return out.str();
}

}  // namespace regrasp
