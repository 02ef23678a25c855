// The problems an oracle keeps (problem_cache.hpp): within their byte limit, least recently used
// dropped first, and a line that runs out of memory answered again with none kept.
#include "regrasp/io/problem_cache.hpp"

#include <gtest/gtest.h>

#include <new>
#include <string>

#include "regrasp/io/oracle.hpp"
#include "regrasp/sampled/sampled_checker.hpp"

namespace regrasp {
namespace {

// A triangle of its own per k: a distinct problem for each.
std::string grasp_line(int k, const std::string& id) {
  std::string line = R"({"id": ")";
  line += id;
  line += R"(", "polygon": [[0, 0], [)";
  line += std::to_string(10 + k);
  line += R"(, 0], [0, 10]], "radius": {"factor": 25}, "query": "grasp", "grasp": [0.1, 0.4, 0.6, 0.9]})";
  return line;
}

// The sampled backend, but for its next `failures` checkers, which run out of memory.
class FailingBackend final : public Backend {
 public:
  std::string name() const override { return "sampled"; }
  std::unique_ptr<Checker> checker(const Problem& problem) const override {
    if (failures > 0) {
      --failures;
      throw std::bad_alloc();
    }
    return sampled_.checker(problem);
  }
  mutable int failures = 0;

 private:
  sampled::SampledBackend sampled_{0.95};
};

TEST(ProblemCache, KeepsProblemsWithinItsBytes) {
  sampled::SampledBackend backend(0.95);
  // Room for a few triangles' checkers (each at least the twice-held key of ~60 bytes).
  const std::size_t limit = 4096;
  Oracle oracle(backend, 0.1, OracleLimits{limit, 4000});
  for (int k = 0; k < 200; ++k) {
    std::string id = "g";
    id += std::to_string(k);
    const LineAnswer a = oracle.answer_line(grasp_line(k, id), k + 1);
    ASSERT_FALSE(a.error) << a.text;
    EXPECT_LE(oracle.cached_bytes(), limit);
  }
  EXPECT_LT(oracle.cached_problems(), 200u);
}

TEST(ProblemCache, ALimitOfZeroKeepsNothingAndAnswersAlike) {
  sampled::SampledBackend backend(0.95);
  Oracle keeping(backend), forgetting(backend, 0.1, OracleLimits{0, 4000});
  for (int k = 0; k < 3; ++k) {
    const std::string line = grasp_line(k % 2, "g");
    EXPECT_EQ(keeping.answer_line(line, 1).text, forgetting.answer_line(line, 1).text);
    EXPECT_EQ(forgetting.cached_problems(), 0u);
    EXPECT_EQ(forgetting.cached_bytes(), 0u);
  }
  EXPECT_EQ(keeping.cached_problems(), 2u);
}

// The cache is keyed by the polygon's and radius's values (a binary encoding, not their text):
// the same values however written share one problem, and any change of value or type makes another.
TEST(ProblemCache, EqualPolygonsAndRadiiShareOneProblemAndNothingElseDoes) {
  sampled::SampledBackend backend(0.95);
  Oracle oracle(backend);
  const auto ask = [&](const std::string& polygon, const std::string& radius) {
    const std::string line = R"({"polygon": )" + polygon + R"(, "radius": )" + radius +
                             R"(, "query": "grasp", "grasp": [0.1, 0.4, 0.6, 0.9]})";
    ASSERT_FALSE(oracle.answer_line(line, 1).error) << line;
  };
  ask("[[0, 0], [12, 0], [0, 10]]", R"({"factor": 25})");
  ask("[ [0,0] , [12,0],[0,10] ]", R"({ "factor":25 })");                   // the same values: the same problem
  ask(R"({"vertices": [[0, 0], [12, 0], [0, 10]]})", R"({"factor": 25})");  // the same polygon, given as an object
  EXPECT_EQ(oracle.cached_problems(), 2u);
  ask("[[0, 0], [12, 0], [0, 10.0]]", R"({"factor": 25})");  // 10.0 is a double, 10 an integer
  ask("[[0, 0], [12, 0], [0, 10]]", R"({"factor": 26})");
  ask("[[0, 0], [12, 0], [0, 10]]", R"("1/2")");
  ask("[[0, 0], [12, 0], [0, 10]]", "0.5");
  ask("[[0, 0], [12, 0], [0, 10]]", R"({"factor": 25})");  // kept
  EXPECT_EQ(oracle.cached_problems(), 6u);
}

TEST(ProblemCache, TheLeastRecentlyUsedGoesFirst) {
  ProblemCache cache(1000);
  auto build = [] { return BoundProblem{}; };
  // Keys of 200 bytes: each counts at least 400 (the key held twice), so two fit.
  const std::string a(200, 'a'), b(200, 'b'), c(200, 'c');
  cache.find_or_build(a, build);
  cache.find_or_build(b, build);
  cache.find_or_build(a, build);  // a used last: b is the older
  cache.find_or_build(c, build);
  EXPECT_EQ(cache.size(), 2u);
  int built = 0;
  auto counting = [&] {
    ++built;
    return BoundProblem{};
  };
  cache.find_or_build(a, counting);
  EXPECT_EQ(built, 0) << "a was kept";
  cache.find_or_build(b, counting);
  EXPECT_EQ(built, 1) << "b was dropped";
}

TEST(ProblemCache, AProblemLargerThanTheLimitIsAnsweredAndNotKept) {
  ProblemCache cache(100);
  const std::string big(200, 'x');
  ProblemCache::Entry& e = cache.find_or_build(big, [] { return BoundProblem{}; });
  EXPECT_GE(e.bytes, 400u);
  EXPECT_EQ(cache.size(), 0u);
  EXPECT_EQ(cache.bytes(), 0u);
}

TEST(ProblemCache, OutOfMemoryKeepsTheLinesId) {
  FailingBackend backend;
  backend.failures = 1;
  Oracle oracle(backend);
  const LineAnswer a = oracle.answer_line(grasp_line(0, "mine"), 7);
  EXPECT_TRUE(a.error);
  EXPECT_TRUE(a.out_of_memory);
  EXPECT_EQ(a.text, R"({"error":"line 7: out of memory answering this line","id":"mine"})");
  EXPECT_FALSE(oracle.answer_line(grasp_line(0, "again"), 8).error) << "the next line is answered afresh";
}

TEST(ProblemCache, ALineOutOfMemoryIsAnsweredAgainWithNothingKept) {
  FailingBackend backend;
  Oracle oracle(backend);
  ASSERT_FALSE(oracle.answer_line(grasp_line(0, "a"), 1).error);
  ASSERT_FALSE(oracle.answer_line(grasp_line(1, "b"), 2).error);
  EXPECT_EQ(oracle.cached_problems(), 2u);
  backend.failures = 1;  // the next checker fails once: the second try, with the cache emptied, fits
  const LineAnswer c = oracle.answer_line(grasp_line(2, "c"), 3);
  EXPECT_FALSE(c.error) << c.text;
  EXPECT_EQ(oracle.cached_problems(), 1u);
}

}  // namespace
}  // namespace regrasp
