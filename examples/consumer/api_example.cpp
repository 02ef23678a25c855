// The smallest use of the library: is this grasp of a rectangle valid, and can it be regrasped?
// Asked of both backends; then a grasp graph of a built-in polygon, one oracle query in JSON, and
// one of the thesis's tables as the experiments library holds it.
#include <iostream>
#include <numbers>

#include "regrasp/decide/checker.hpp"
#include "regrasp/exact/exact_checker.hpp"
#include "regrasp/experiments/thesis_tables.hpp"
#include "regrasp/io/builtin_data.hpp"
#include "regrasp/io/oracle.hpp"
#include "regrasp/plan/grasp_graph.hpp"
#include "regrasp/sampled/sampled_checker.hpp"

int main() {
  using namespace regrasp;
  const Polygon rectangle(
      {{Rational(0), Rational(0)}, {Rational(4), Rational(0)}, {Rational(4), Rational(2)}, {Rational(0), Rational(2)}});
  const Problem problem(rectangle, FingerRadius::absolute(Rational(1, 10)));
  // A checker is bound to its problem (which must outlive it).
  const sampled::SampledChecker checker(problem, 0.95);
  // One finger per edge, placed by arc length from the origin (the start of the bottom edge's
  // offset segment); each corner arc is r·π/2 long.
  const double L = problem.boundary.length(), arc = problem.radius * std::numbers::pi / 2;
  auto grasp = [&](double bottom_x, double right_y, double top_x, double left_y) {
    return Grasp{FingerParameter::make(bottom_x / L, "bottom"), FingerParameter::make((4 + arc + right_y) / L, "right"),
                 FingerParameter::make((6 + 2 * arc + 4 - top_x) / L, "top"),
                 FingerParameter::make((10 + 3 * arc + 2 - left_y) / L, "left")};
  };
  const Grasp from = grasp(1.0, 1.5, 3.0, 0.5), to = grasp(1.2, 1.3, 2.8, 0.7);
  const exact::ExactChecker certified(problem);
  const RegraspMotion motion = RegraspMotion::make(from, to, {0, 1, 2, 3}, Interpolation::shortest);
  for (const Checker* c : {static_cast<const Checker*>(&checker), static_cast<const Checker*>(&certified)}) {
    std::cout << c->name() << " grasp: " << to_string(c->check_grasp(from).verdict) << '\n';
    std::cout << c->name() << " parallel regrasp: " << to_string(c->check_parallel(motion).verdict) << '\n';
  }
  // The thesis's P1 with fingers of radius d/25, a graph of 10 random grasps.
  const Problem p1(*builtin_polygon("P1"), FingerRadius::relative(Rational(25)));
  RandomGraphSpec spec;
  spec.grasps = 10;
  const GraspGraph graph = build_random_grasp_graph(exact::ExactChecker(p1), spec);
  std::cout << "P1 grasp graph: " << graph.parallel.edges << " parallel edges of " << graph.pairs.size() << '\n';
  // The oracle binds a checker of its backend to each problem it is asked about.
  const exact::ExactBackend backend;
  Oracle oracle(backend);
  const auto answer = oracle.answer(nlohmann::json::parse(
      R"({"id": "a", "polygon": "P1", "radius": {"factor": 25}, "query": "grasp", "grasp": [0.05, 0.3, 0.55, 0.8]})"));
  std::cout << "oracle: " << answer.dump() << '\n';
  // Four polygons and their average, at two radii.
  std::cout << "thesis Table 3.1: " << experiments::thesis_table("3_1").rows.size() << " rows\n";
  return 0;
}
