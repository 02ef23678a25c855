// The bounds of the reproductions' written verdicts come from examples/data/thesis/
// conclusion_thresholds.csv, compiled into regrasp::experiments.
#include <gtest/gtest.h>

#include <stdexcept>

#include "regrasp/experiments/thesis_tables.hpp"

namespace regrasp::experiments {
namespace {

TEST(ConclusionThresholds, AreReadFromTheDataFile) {
  const ConclusionThreshold twice = conclusion_threshold("ch3_edges_parallel_over_sequential");
  EXPECT_EQ(twice.low, 1.5);
  EXPECT_EQ(twice.high, 2.5);
  const ConclusionThreshold hardly = conclusion_threshold("ch3_largest_component_change");
  EXPECT_FALSE(hardly.low.has_value());
  EXPECT_EQ(hardly.high, 5.0);
  EXPECT_EQ(conclusion_threshold("ch4_connection_spread_edges").low, 20.0);
  // Every claim names its thesis section and the figure it bounds.
  const CsvTable t = conclusion_thresholds();
  ASSERT_EQ(t.header, (std::vector<std::string>{"claim", "section", "low", "high", "figure"}));
  EXPECT_EQ(t.rows.size(), 7u);
  for (const auto& row : t.rows) {
    ASSERT_EQ(row.size(), 5u) << row[0];
    EXPECT_FALSE(row[1].empty()) << row[0];
    EXPECT_FALSE(row[4].empty()) << row[0];
    EXPECT_TRUE(!row[2].empty() || !row[3].empty()) << row[0] << " bounds nothing";
  }
}

TEST(ConclusionThresholds, HoldStrictlyInsideTheirBounds) {
  const ConclusionThreshold twice = conclusion_threshold("ch4_edges_parallel_over_sequential");
  EXPECT_TRUE(twice.holds(2.0));
  EXPECT_FALSE(twice.holds(1.5));
  EXPECT_FALSE(twice.holds(2.5));
  EXPECT_FALSE(twice.holds(3.0));
  const ConclusionThreshold under = conclusion_threshold("ch4_connection_spread");
  EXPECT_TRUE(under.holds(-1.0));  // no lower bound
  EXPECT_TRUE(under.holds(0.1499));
  EXPECT_FALSE(under.holds(0.15));
  EXPECT_EQ(holds_text(true), "**holds**");
  EXPECT_EQ(holds_text(false), "**does not hold**");
}

TEST(ConclusionThresholds, AnUnknownClaimIsADefectNotAnInputError) {
  EXPECT_THROW(conclusion_threshold("no_such_claim"), std::logic_error);
}

}  // namespace
}  // namespace regrasp::experiments
