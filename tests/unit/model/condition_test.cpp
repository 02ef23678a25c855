// The ten conditions as values (model/condition.hpp) and their text (io/answer_json.hpp).
#include "regrasp/model/condition.hpp"

#include <gtest/gtest.h>

#include "regrasp/io/answer_json.hpp"

namespace regrasp {
namespace {

TEST(Condition, NamesTheCofactorsAndThePairsInTheirOrder) {
  EXPECT_TRUE(is_cofactor(Condition::cofactor3));
  EXPECT_FALSE(is_cofactor(Condition::fingers01));
  EXPECT_EQ(cofactor_of(cofactor_condition(2)), 2);
  EXPECT_EQ(index_of(pair_condition(0)), 4);
  EXPECT_EQ(pair_condition(4), Condition::fingers13);
  EXPECT_EQ(fingers_of(Condition::fingers23), (std::array<int, 2>{2, 3}));
  for (int p = 0; p < 6; ++p) EXPECT_EQ(fingers_of(pair_condition(p)), kFingerPairs[static_cast<std::size_t>(p)]);
  EXPECT_EQ(condition_text(Condition::cofactor1), "cofactor 1");
  EXPECT_EQ(condition_text(Condition::fingers03), "fingers 0,3");
}

TEST(ConditionSet, HoldsConditionsAsTheirBits) {
  EXPECT_TRUE(ConditionSet().empty());
  EXPECT_EQ(ConditionSet::all().bits(), 0x3ffu);
  EXPECT_EQ((ConditionSet::cofactors() | ConditionSet::pairs()), ConditionSet::all());
  EXPECT_TRUE((ConditionSet::cofactors() & ConditionSet::pairs()).empty());
  ConditionSet s = Condition::fingers12;
  s.insert(Condition::cofactor2);
  EXPECT_TRUE(s.contains(Condition::fingers12));
  EXPECT_TRUE(s.contains(Condition::cofactor2));
  EXPECT_FALSE(s.contains(Condition::cofactor0));
  EXPECT_EQ(s.first(), Condition::cofactor2);
  EXPECT_EQ((s - ConditionSet::cofactors()).first(), Condition::fingers12);
  s.erase(Condition::fingers12);
  EXPECT_EQ(s, ConditionSet(Condition::cofactor2));
  EXPECT_EQ(ConditionSet::from_bits(0xffffu), ConditionSet::all());
}

}  // namespace
}  // namespace regrasp
