// Pictures (svg_drawing.hpp): the finger locus of a simple polygon drawn with its notches and a
// legend. (The other pictures are checked byte for byte by the golden outputs.)
#include "regrasp/io/svg_drawing.hpp"

#include <gtest/gtest.h>

#include <string>

#include "text_count.hpp"

namespace regrasp {
namespace {

using test::count;

TEST(SvgLocus, AUIsDrawnWithItsTwoNotchesNamedAndALegend) {
  const std::vector<Vec2> u{{0, 0}, {6, 0}, {6, 5}, {4, 5}, {4, 2}, {2, 2}, {2, 5}, {0, 5}};
  const FingerLocus locus = finger_locus(u, 0.4);
  const std::string svg = svg_locus(u, 0.4, locus, "a U at r = 0.4");
  EXPECT_EQ(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u);
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
  EXPECT_EQ(count(svg, "class=\"locus\""), 1u);
  EXPECT_EQ(count(svg, "class=\"notch\""), 2u);
  // Six quarter arcs about the convex corners, each an SVG arc command.
  EXPECT_EQ(count(svg, " A "), 6u);
  // The notches name the features they touch: the pocket's walls and its floor.
  EXPECT_NE(svg.find("notch 0: touches edge 3 and edge 4"), std::string::npos) << svg;
  EXPECT_NE(svg.find("notch 1: touches edge 4 and edge 5"), std::string::npos) << svg;
  EXPECT_NE(svg.find("red: its 2 notches"), std::string::npos);
  EXPECT_NE(svg.find("a U at r = 0.4"), std::string::npos);
  // The same picture every time.
  EXPECT_EQ(svg, svg_locus(u, 0.4, finger_locus(u, 0.4), "a U at r = 0.4"));
}

}  // namespace
}  // namespace regrasp
