// The structure of docs/model.md §8 that the exact backend's piece rules rest on, checked by direct
// high-precision evaluation (the independent MPFI checker), and the rules' certified signs
// checked on dense samples: proofs/affine_cofactors.md, proofs/arc_sinusoid.md,
// proofs/certified_subdivision.md ("Derivative bounds").
#include <gtest/gtest.h>

#include <fstream>

#include "motion_query.hpp"
#include "interval_filter.hpp"
#include "certified_boundary.hpp"
#include "regrasp/io/json_format.hpp"
#include "regrasp/plan/random_grasps.hpp"
#include "regrasp/model/regrasp_motion.hpp"

namespace regrasp {
namespace {

using exact::IntervalBoundary;

Problem builtin(const char* name, const char* k) {
  std::ifstream in(std::string(REGRASP_DATA_DIR) + "/polygons/" + name + ".json");
  return Problem(Polygon(polygon_from_json(nlohmann::json::parse(in), name)),
                 FingerRadius::relative(parse_rational(k, "k")));
}

RegraspMotion random_motion(Rng& rng) {
  return RegraspMotion::make(random_grasp(rng), random_grasp(rng), {0, 1, 2, 3}, Interpolation::shortest);
}

// The conditions at t of the parallel stage (finger < 0), or of the sequential stage in which
// `finger` moves first, evaluated by the independent re-checker (MPFI, its own stages).
recheck::ConditionValues values_at(const Problem& p, const RegraspMotion& m, int finger, const Rational& t,
                                   long precision = 256) {
  if (finger < 0)
    return recheck::condition_values(test::recheck_query(p, m, Method::parallel, std::nullopt), std::nullopt, 0, t,
                                     precision);
  Order o{finger, 0, 0, 0};
  for (int i = 0, k = 1; i < 4; ++i)
    if (i != finger) o[k++] = i;
  return recheck::condition_values(test::recheck_query(p, m, Method::sequential, o), o, 0, t, precision);
}

bool moving_on_segments_only(const Stage& stage, const Piece& piece) {
  for (int i = 0; i < 4; ++i)
    if (stage.fingers[i].moves() && piece.feature[i] % 2 != 0) return false;
  return true;
}

Rational magnitude(const Rational& q) { return q < 0 ? Rational(-q) : q; }

TEST(PieceLemmas, CofactorsAreAffineAndDistancesQuadraticOnSegmentPieces) {
  // Four equally spaced instants t_k = t_0 + kh of a piece: an affine μ has zero second
  // difference, a quadratic D zero third difference (up to the evaluation's width).
  const Problem p = builtin("P1", "75");
  Rng rng(31);
  int pieces_checked = 0;
  for (int m = 0; m < 60; ++m) {
    const RegraspMotion motion = random_motion(rng);
    const Stage stage = parallel_stage(motion);
    for (const Piece& piece : pieces(stage, p.boundary)) {
      if (!moving_on_segments_only(stage, piece) || piece.t1 - piece.t0 < 1e-3) continue;
      const double h = (piece.t1 - piece.t0) / 5;
      std::array<recheck::ConditionValues, 4> v;
      for (int k = 0; k < 4; ++k) v[k] = values_at(p, motion, -1, Rational(piece.t0) + (k + 1) * Rational(h));
      for (int c = 0; c < 10; ++c) {
        const Rational second = v[2].mid[c] - 2 * v[1].mid[c] + v[0].mid[c];
        const Rational third = v[3].mid[c] - 3 * v[2].mid[c] + 3 * v[1].mid[c] - v[0].mid[c];
        const Rational& residual = c < 4 ? second : third;
        EXPECT_LT(to_double(magnitude(residual)), 1e-60) << "condition " << c << " on a piece at t = " << piece.t0;
      }
      ++pieces_checked;
    }
  }
  EXPECT_GT(pieces_checked, 100);
}

TEST(PieceLemmas, OneFingerMovingOnAnArcGivesASinusoid) {
  // f(φ) = A cos φ + B sin φ at equally spaced angles φ_k (equal steps in t are equal steps in
  // φ): f_0 + f_2 = 2 cos h · f_1 and f_1 + f_3 = 2 cos h · f_2, so (f_0 + f_2) f_2 = (f_1 + f_3) f_1.
  // A constant term would break it. Large fingers (d/4) make long arcs.
  const Problem p = builtin("P2", "4");
  Rng rng(32);
  int pieces_checked = 0;
  for (int m = 0; m < 200 && pieces_checked < 40; ++m) {
    const RegraspMotion motion = random_motion(rng);
    for (int finger = 0; finger < 4; ++finger) {
      const Stage stage = sequential_stage(motion, finger, 0);
      if (!stage.fingers[finger].moves()) continue;
      for (const Piece& piece : pieces(stage, p.boundary)) {
        if (piece.feature[finger] % 2 == 0 || piece.t1 - piece.t0 < 1e-3) continue;
        const double h = (piece.t1 - piece.t0) / 5;
        std::array<recheck::ConditionValues, 4> v;
        for (int k = 0; k < 4; ++k) v[k] = values_at(p, motion, finger, Rational(piece.t0) + (k + 1) * Rational(h));
        for (int c = 0; c < 4; ++c) {
          if (c == finger) continue;  // the cofactor without the moving finger is constant
          const Rational residual =
              (v[0].mid[c] + v[2].mid[c]) * v[2].mid[c] - (v[1].mid[c] + v[3].mid[c]) * v[1].mid[c];
          EXPECT_LT(to_double(magnitude(residual)), 1e-60)
              << "cofactor " << c << " with finger " << finger << " on an arc";
        }
        ++pieces_checked;
      }
    }
  }
  EXPECT_GE(pieces_checked, 40);
}

// Every sign a rule certifies on a piece holds at dense instants of it (MPFI at 128 bits).
void check_rules_on(const Problem& p, std::uint64_t seed, std::array<int, 4>& used) {
  const exact::CertifiedBoundary b64(p, 64);
  const IntervalBoundary filter(b64);
  Rng rng(seed);
  for (int m = 0; m < 40; ++m) {
    const RegraspMotion motion = random_motion(rng);
    std::vector<Stage> stages{parallel_stage(motion)};
    for (int finger = 0; finger < 4; ++finger) stages.push_back(sequential_stage(motion, finger, 0));
    for (std::size_t si = 0; si < stages.size(); ++si) {
      const Stage& stage = stages[si];
      std::vector<std::array<double, 2>> spans;
      double at = 0;
      for (const auto& bracket : filter.junction_brackets(stage)) {
        if (bracket[0] > at) spans.push_back({at, bracket[0]});
        at = std::max(at, bracket[1]);
      }
      if (at < 1) spans.push_back({at, 1.0});
      for (const auto& span : spans) {
        IntervalBoundary::Instant a, z;
        if (!filter.instant(stage, span[0], span[0], a) || !filter.instant(stage, span[1], span[1], z)) continue;
        exact::FilteredSigns fs;
        double candidate = 0;
        const auto rule = filter.piece_signs(stage, a, z, span[0], span[1], ConditionSet::all(), fs, candidate);
        ++used[static_cast<int>(rule)];
        if (rule == IntervalBoundary::PieceRule::none) continue;
        for (int k = 0; k <= 8; ++k) {
          const Rational t(span[0] + (span[1] - span[0]) * k / 8);
          const recheck::ConditionValues v = values_at(p, motion, static_cast<int>(si) - 1, t, 128);
          for (int c = 0; c < 10; ++c) {
            if (fs.sign[c] == Sign::undecided) continue;
            EXPECT_EQ(fs.sign[c], v.mid[c] > 0 ? Sign::positive : Sign::negative)
                << "condition " << c << " by rule " << static_cast<int>(rule) << " at t = " << to_double(t);
          }
        }
      }
    }
  }
}

TEST(PieceRules, CertifiedSignsHoldOnDenseSamples) {
  std::array<int, 4> used{};
  check_rules_on(builtin("P1", "75"), 41, used);
  check_rules_on(builtin("P3", "6"), 42, used);  // large fingers: arcs are often crossed
  // Every rule was exercised: affine, sinusoid, derivative.
  EXPECT_GT(used[1], 100);
  EXPECT_GT(used[2], 10);
  EXPECT_GT(used[3], 10);
}

}  // namespace
}  // namespace regrasp
