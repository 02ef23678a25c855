// One HTML page per run of `reproduce` or `study` (docs/cli.md): the run's Markdown reports in
// order, their tables as tables and their SVG plots inline, readable in any browser with no
// JavaScript and no other file. The Markdown is the project's own (TextTable, the report
// writers), so only the subset they write is rendered: headings, paragraphs, block quotes,
// bullet and numbered lists (nested by two spaces), pipe tables with alignment rows, fenced
// code, and inline code, bold, emphasis, links and images.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace regrasp {

/// The page: each of `documents` (names of Markdown files among `files`, in order) in its own
/// section, titled by the first one's heading. An image whose source is an SVG among `files` is drawn inline; a link to
/// one of `documents` goes to its section; any other link stays relative (the run's CSV files
/// beside the page). Text is escaped; nothing from the files can add markup of its own.
std::string report_html(const std::vector<std::pair<std::string, std::string>>& files,
                        const std::vector<std::string>& documents);

/// One Markdown text rendered as an HTML fragment under the same rules (`svgs` the files an image
/// may name, `sections` the documents a link may name).
std::string markdown_html(const std::string& markdown, const std::vector<std::pair<std::string, std::string>>& svgs,
                          const std::vector<std::string>& sections);

}  // namespace regrasp
