// An independent re-checker of the oracle's exact answers, written from the specification
// (docs/model.md) alone. It reads a query as the oracle takes it (its JSON: polygon, radius,
// the grasps, method, order, mapping rule, interpolation) and builds everything itself: the
// rationals, the offset boundary (MPFI intervals instead of Arb balls, exterior angles by acos
// instead of atan2) or a simple polygon's finger locus (finger_locus.cpp), the finger mapping, the travels, the stages
// and their instants, the wrenches and a determinant expansion along the torque column (the library expands along the
// f_x row). It links against GMP, MPFR, MPFI and nlohmann-json only, and includes no regrasp header: a wrong mapping,
// travel, stage or contact interpolation in the library cannot hide here.
#pragma once

#include <gmpxx.h>

#include <array>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace recheck {

using Q = mpq_class;
using Order = std::array<int, 4>;

/// A feature of the polygon a contact lies on: edge i, or (edge false) the convex vertex i.
struct Feature {
  bool edge = true;
  std::size_t index = 0;
};

/// One finger as a query gives it: a parameter s ∈ [0, 1), or an exact contact — on an edge, at
/// a vertex, or at the notch between two features of a simple polygon's finger locus.
struct Finger {
  enum class Kind { parameter, edge, vertex, notch };
  Kind kind = Kind::parameter;
  Q s;                    // parameter
  std::size_t index = 0;  // edge or vertex
  Q lambda;               // edge
  Q dx, dy;               // vertex: the direction
  std::array<Feature, 2> notch{};
};

/// A query of the oracle, read by this checker's own code. Polygons must be given by their
/// vertices (the built-in names are the library's data).
struct Query {
  std::vector<std::array<Q, 2>> vertices;
  Q radius;  // r, or the factor K of r = d_P / K
  bool relative = false;
  bool regrasp = false;  // else a grasp query
  std::array<Finger, 4> grasp, from, to;
  bool sequential = false;
  std::optional<Order> order;
  bool thesis_mapping = false;
  bool direct = false;  // the `direct` interpolation, else `shortest`
};

/// This checker's own finger locus Γ of a counter-clockwise simple polygon at r² = r2
/// (finger_locus.cpp), summed up: its pieces from the origin, counter-clockwise, each a feature
/// (an offset segment's edge, or an arc's vertex) and whether a notch follows it, and its length
/// enclosed in doubles. Throws std::runtime_error where the enclosures cannot settle it.
struct LocusSummary {
  struct Piece {
    Feature feature;
    bool notch_after = false;
  };
  std::vector<Piece> pieces;
  std::array<double, 2> length{};
};
LocusSummary finger_locus_summary(const std::vector<std::array<Q, 2>>& vertices, const Q& r2, long precision = 256);

/// Reads an oracle query; throws std::runtime_error for what it does not understand.
Query read_query(const nlohmann::json& query);

/// The finger mapping the specification chooses for a regrasp query (docs/model.md §6).
Order mapping_of(const Query& q);

/// Re-checks the exact backend's answer to `q`: "" when every claim it makes holds (the mapping,
/// a witness at its exact instant, every range of a certificate by subdivision, a grasp's
/// conditions), else what does not. `degenerate` answers are checked only for consistency.
/// A polygon that is not strictly convex: grasps and regrasps by parameters are re-checked on this
/// checker's own finger locus Γ (docs/model.md §2's note), across notches by every choice of side
/// of a finger that may be at one; a grasp of exact contacts (edge, vertex or notch) from the
/// contacts themselves — each disc clear of the other edges, a notch's centre solved from its two
/// offsets, form closure with every contact by this checker's own positive-span test, each centre
/// on its Γ (not in a pocket closed at the radius); a regrasp between exact contacts along this
/// checker's own routes on its Γ (locus_route.cpp), each notch instant k/m a state with both of
/// the crossing finger's contacts. Fingers of both kinds in one query are answered kNotRechecked.
std::string check_answer(const Query& q, const nlohmann::json& answer, long precision = 256, int extra_depth = 24);
inline constexpr const char* kNotRechecked =
    "not re-checked: exact contacts mixed with parameters on a polygon that is not convex";
/// Whether every consecutive turn of the vertex list is strictly left and the edges go round once.
bool strictly_convex(const std::vector<std::array<Q, 2>>& vertices);

/// Re-checks the exact backend's answer to a `move` query (its JSON; polygon by vertices, the
/// environment as an object): for `invalid`, that at the witness's t the part it names certainly
/// meets the obstacle or bounds it names; for `valid`, that every clearance of the certificate
/// holds at its t, that its speed is at least this checker's bound on the part's point speed and
/// its range no longer than clearance over speed (a separation's gap along its direction, against
/// the obstacle's exact vertices, and its speed along it, the same way), and that every (target,
/// part) is covered on [0, 1]. "" when every claim holds.
std::string check_move_answer(const nlohmann::json& query, const nlohmann::json& answer, long precision = 256);

/// Whether the state of stage `stage` (of `order` when sequential) certainly fails at every t of
/// [t0, t1] (a distance certainly at most 2r throughout — at one instant, also exactly 2r — or
/// two cofactors certainly of opposite signs, or at one instant one exactly zero).
bool certainly_invalid(const Query& q, const std::optional<Order>& order, int stage, const Q& t0, const Q& t1,
                       long precision = 256);

/// The ten conditions (0–3 cofactors, 4–9 the pairs' |c_i − c_j|² − 4r²) at t as MPFI midpoints
/// (exact rationals), with the largest enclosure width.
struct ConditionValues {
  std::array<Q, 10> mid;
  double width = 0;
};
ConditionValues condition_values(const Query& q, const std::optional<Order>& order, int stage, const Q& t,
                                 long precision = 256);

/// For a regrasp between exact contacts whose centres are rational (r and the edge lengths
/// involved rational): the ten conditions at t in exact rational arithmetic.
std::array<Q, 10> exact_contact_conditions(const Query& q, const std::optional<Order>& order, int stage, const Q& t);

}  // namespace recheck
