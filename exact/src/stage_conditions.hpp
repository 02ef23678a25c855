// The ten conditions of a state (docs/model.md §3–§4: four cofactors, six finger distances
// |c_i − c_j|² − 4r²): enclosed in balls over a t-range of a stage, their signs judged, and a
// failure or an open condition reported. Shared by the grasp decision, the stage search and the
// proofs of a zero nearby.
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <CGAL/mpq_class.h>
#include <boost/container/small_vector.hpp>

#include "certified_boundary.hpp"
#include "interval_filter.hpp"
#include "problem_geometry.hpp"
#include "regrasp/decide/answers.hpp"
#include "regrasp/exact/exact_checker.hpp"
#include "regrasp/model/feasibility.hpp"
#include "regrasp/model/form_closure.hpp"
#include "regrasp/model/regrasp_motion.hpp"

namespace regrasp::exact {

// Held in place while small: most stages have a few spans and nothing left to subdivide, and a
// heap allocation per list would cost as much as deciding a short stage.
template <class T>
using Few = boost::container::small_vector<T, 16>;

// One finger's enclosures at one precision.
struct Finger {
  FingerEnclosure state;
  WrenchT<Ball> wrench;
  int segment = -1;  // the edge, when certainly on one segment over the range
};

// The conditions enclosed over a t-range: 4 cofactors, 6 finger distances (positive when the
// pair is apart).
struct Enclosures {
  std::array<Ball, 4> cofactor;
  std::array<Ball, 6> distance;
  const Ball& of(Condition c) const {
    return is_cofactor(c) ? cofactor[static_cast<std::size_t>(cofactor_of(c))]
                          : distance[static_cast<std::size_t>(pair_of(c))];
  }
};

// A finger's wrench (docs/model.md §3) in balls at working precision p; the cofactors are then
// form_closure.hpp's expression, the one every number type uses.
WrenchT<Ball> wrench_of(const FingerEnclosure& f, slong p);
// The exact parameter range of one finger over t ∈ [t0, t1], as at most two ranges in [0, 1]
// (a moving finger may cross the origin).
std::vector<std::array<Rational, 2>> parameter_ranges(const StageFinger& f, const Rational& t0, const Rational& t1);
// One finger's state over t ∈ [t0, t1] of a stage between parameters: the hull of its states
// over the parameter ranges it passes. `segment`, if given, is set to the edge it is certainly on
// over the whole range, else to −1.
FingerEnclosure enclose_travel(const CertifiedBoundary& b, const StageFinger& f, const Rational& t0, const Rational& t1,
                               int* segment = nullptr);
// The conditions in `wanted` from four fingers' enclosures;
// the others are left indeterminate (they certify nothing).
Enclosures conditions_of(const std::array<const Finger*, 4>& f, const ProblemGeometry& geometry, const Ball& radius,
                         slong prec, ConditionSet wanted);
// The report of a condition that could not be settled on [t0, t1].
Degeneracy degeneracy_of(const Enclosures& e, Condition open, const Rational& t0, const Rational& t1, slong prec);
// The text of a filter's enclosure [lo, hi], as a ball's (exact conversions of the ends); an
// enclosure the filter could not make reads as indeterminate.
std::string interval_text(double lo, double hi);

// The verdict on one state from its enclosures: certified failure, certified validity, or not
// settled (which conditions are open).
struct PointJudgement {
  bool failed = false, settled = false;
  Condition failing = Condition::cofactor0;  // when failed
  int sign = 0;                              // the common cofactor sign when settled
};

// What the enclosures certify about the ten conditions' signs (Sign, form_closure.hpp).
using Signs = std::array<Sign, kConditionCount>;  // indexed by index_of(Condition)
Signs signs_of(const Enclosures& e);
Signs signs_of(const std::array<Interval, 10>& v);
// The cofactors' signs, as form_closure_failure takes them.
inline std::array<Sign, 4> cofactor_signs(const Signs& s) { return {s[0], s[1], s[2], s[3]}; }
PointJudgement judge(const Signs& s);
inline PointJudgement judge_point(const Enclosures& e) { return judge(signs_of(e)); }

// Evaluates the conditions of one stage over t-ranges, at a given precision.
class StageEvaluator {
 public:
  StageEvaluator(const ProblemGeometry& geometry, const Stage& stage) : geometry_(geometry), stage_(stage) {}

  /// The conditions in `wanted` over [t0, t1]; the others are
  /// left indeterminate (they certify nothing).
  Enclosures evaluate(const Rational& t0, const Rational& t1, slong prec, ConditionSet wanted = ConditionSet::all());

 private:
  Finger enclose(const CertifiedBoundary& b, int i, const Rational& t0, const Rational& t1, slong prec) const;

  const ProblemGeometry& geometry_;
  const Stage& stage_;
  std::array<std::map<slong, std::optional<Finger>>, 4> standing_;
};

// The precision reported for what the double-interval filter settled.
inline constexpr slong kFilterPrecision = 53;

// A state's judgement, at the precision that settled it, with what a witness at it needs: the
// filter's values when the filter settled it (precision 53), else the balls.
struct SettledPoint {
  PointJudgement judgement;
  slong precision = 0;
  // The balls of the conditions when the filter did not settle the point: most points never
  // need them, and ten balls made and freed per point (or an optional in place, which is
  // cleared whenever it is made) would be paid at every point.
  std::unique_ptr<Enclosures> balls;
  bool by_filter = false;  // settled by the filter: its values are `filtered`
  std::array<Interval, 10> filtered;
};

// `invalid` without a witness, for verdicts alone (no witness is made to be dropped).
RegraspAnswer invalid_verdict();
// The witness of a failure at t.
Witness make_witness(const Rational& t, const SettledPoint& p);

// docs/model.md §8's contract for a degenerate answer at the configuration `s`: a configuration
// where d's condition is exactly zero lies within 2^-40 in some finger's parameter (the finger
// and the bits are set in `d` when shown).
void prove_nearby_zero(const ProblemGeometry& geometry, const std::array<Rational, 4>& s, const ExactOptions& options,
                       Degeneracy& d);
// The four exact parameters of a stage at t.
std::array<Rational, 4> parameters_at(const Stage& stage, const Rational& t);

}  // namespace regrasp::exact
