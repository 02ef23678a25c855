// The HTML page of a run's reports (report_html.hpp): each construct the report writers use,
// rendered as hand-written here; text escaped; SVG plots drawn in; links between the reports
// kept inside the page.
#include "regrasp/io/report_html.hpp"

#include <gtest/gtest.h>

namespace regrasp {
namespace {

std::string html(const std::string& markdown) { return markdown_html(markdown, {}, {}); }

TEST(ReportHtml, RendersHeadingsParagraphsAndInlineMarks) {
  EXPECT_EQ(html("# Title\n\nOne line\nand the next.\n"), "<h1>Title</h1>\n<p>One line\nand the next.</p>\n");
  EXPECT_EQ(html("## A `x < y` **bold** and *emphasis*"),
            "<h2>A <code>x &lt; y</code> <strong>bold</strong> and <em>emphasis</em></h2>\n");
  // A lone star is text, and markup in the text is escaped, never passed on.
  EXPECT_EQ(html("2 * 3 <script>\"&\""), "<p>2 * 3 &lt;script&gt;&quot;&amp;&quot;</p>\n");
  // Lines that look like a block's start but are none are text (and end a paragraph before them).
  EXPECT_EQ(html("#1 of 3\n>x\n"), "<p>#1 of 3</p>\n<p>&gt;x</p>\n");
  EXPECT_EQ(html("> **A quick run**: indicative.\n"),
            "<blockquote><p><strong>A quick run</strong>: indicative.</p></blockquote>\n");
}

// Each table in a box of its own that scrolls sideways when the table is wider than the page.
TEST(ReportHtml, RendersTablesWithTheirAlignment) {
  EXPECT_EQ(html("| polygon | edges |\n| --- | ---: |\n| P1 | 10.00 |\n| `a|b` | - |\n"),
            "<div class=\"wide\"><table>\n<tr><th>polygon</th><th class=\"right\">edges</th></tr>\n"
            "<tr><td>P1</td><td class=\"right\">10.00</td></tr>\n"
            "<tr><td><code>a|b</code></td><td class=\"right\">-</td></tr>\n</table></div>\n");
}

TEST(ReportHtml, NestsListsByIndentation) {
  EXPECT_EQ(html("- one\n  - one a\n  - one b\n- two\n  continued\n\n1. first\n2. second\n"),
            "<ul>\n<li>one\n<ul>\n<li>one a</li>\n<li>one b</li>\n</ul>\n</li>\n<li>two\ncontinued</li>\n</ul>\n"
            "<ol>\n<li>first</li>\n<li>second</li>\n</ol>\n");
}

TEST(ReportHtml, KeepsCodeBlocksAsTheyAre) {
  EXPECT_EQ(html("```\n**not bold** <b>\n```\n"), "<pre><code>**not bold** &lt;b&gt;\n</code></pre>\n");
}

TEST(ReportHtml, DrawsTheRunsPlotsAndLinksItsReportsInsideThePage) {
  const std::vector<std::pair<std::string, std::string>> files{
      {"report.md",
       "# Study\n\nSee [the comparison](comparison.md) and [the data](sampling.csv).\n\n"
       "![rate against overlap](plot.svg)\n\n![elsewhere](other.svg)\n"},
      {"comparison.md", "# Comparison\n"},
      {"plot.svg", "<?xml version=\"1.0\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\"><rect/></svg>\n"}};
  const std::string page = report_html(files, {"report.md", "comparison.md"});
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(page.find("<title>Study</title>"), std::string::npos);
  EXPECT_NE(page.find("<section id=\"report-md\">\n<h1>Study</h1>"), std::string::npos);
  EXPECT_NE(page.find("<section id=\"comparison-md\">\n<h1>Comparison</h1>"), std::string::npos);
  EXPECT_NE(page.find("<a href=\"#comparison-md\">the comparison</a>"), std::string::npos);
  EXPECT_NE(page.find("<a href=\"sampling.csv\">the data</a>"), std::string::npos);
  // The plot inline, without its XML declaration; an SVG not among the files stays a reference.
  EXPECT_NE(page.find("<figure><svg xmlns=\"http://www.w3.org/2000/svg\"><rect/></svg>\n<figcaption>rate against "
                      "overlap</figcaption></figure>"),
            std::string::npos);
  EXPECT_EQ(page.find("<?xml"), std::string::npos);
  EXPECT_NE(page.find("<img src=\"other.svg\" alt=\"elsewhere\">"), std::string::npos);
  EXPECT_EQ(page.find("<script"), std::string::npos);
}

}  // namespace
}  // namespace regrasp
