// The reproduced tables drawn (reproduction_plots.hpp): each panel and series of a small tidy
// table, by hand; the thesis's missing numbers ("-", an empty cell) left out; nothing for an
// empty table.
#include <gtest/gtest.h>

#include <string>

#include "text_count.hpp"

#include "regrasp/experiments/reproduction_plots.hpp"

namespace regrasp::experiments {
namespace {

using test::count;

TEST(ReproductionPlots, Table32IsAPanelPerPolygonRadiusAndMethodWithTheExactCountFlat) {
  const std::string csv =
      "polygon,radius,method,quantity,source,value\n"
      "P1,d/25,parallel,edges (o = 0.80),thesis,683.28\n"
      "P1,d/25,parallel,edges (o = 0.80),sampled,526.56\n"
      "P1,d/25,parallel,edges (o = 0.95),thesis,690\n"
      "P1,d/25,parallel,edges (o = 0.95),sampled,520\n"
      "P1,d/25,parallel,edges,exact,515\n"
      "P2,d/75,sequential,edges (o = 0.80),thesis,\n"
      "P2,d/75,sequential,edges (o = 0.80),sampled,80\n";
  const std::string svg = table_3_2_plot(csv);
  ASSERT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("P1, d/25, parallel"), std::string::npos);
  EXPECT_NE(svg.find("P2, d/75, sequential"), std::string::npos);
  EXPECT_NE(svg.find("Table 3.2: grasp-graph edges against the overlap o"), std::string::npos);
  // The legend names the three sources once each (from the first panel).
  EXPECT_EQ(count(svg, "the thesis (sampled)"), 1u);
  EXPECT_EQ(count(svg, "exact (no o)"), 1u);
  EXPECT_EQ(table_3_2_plot("polygon,radius,method,quantity,source,value\n"), "");
}

TEST(ReproductionPlots, Table41IsAPanelPerQuantityOverTheMethods) {
  const std::string csv =
      "method,quantity,source,value\n"
      "Sp,edges (sd 0.1),thesis,135.88\n"
      "Sp,edges (sd 0.1),sampled,5.6\n"
      "Sp,edges (sd 0.1),exact,5.4\n"
      "Mp,edges (sd 0.1),thesis,\n"
      "Mp,edges (sd 0.1),sampled,9\n"
      "Sp,collisions (sd 0.1),sampled,40\n";
  const std::string svg = table_4_1_plot(csv);
  ASSERT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find(">edges (sd 0.1)<"), std::string::npos);
  EXPECT_NE(svg.find(">collisions (sd 0.1)<"), std::string::npos);
  EXPECT_NE(svg.find(">Sp<"), std::string::npos);
  EXPECT_NE(svg.find(">Mp<"), std::string::npos);
  EXPECT_EQ(table_4_1_plot(""), "");
}

}  // namespace
}  // namespace regrasp::experiments
