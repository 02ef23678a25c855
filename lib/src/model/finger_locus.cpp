#include "regrasp/model/finger_locus.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <utility>

#include "regrasp/model/input_error.hpp"
#include "regrasp/model/obstacle_index.hpp"
#include "regrasp/model/positive_span.hpp"
#include "regrasp/model/wrench.hpp"

namespace regrasp {

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

struct LocusGeometry {
  const std::vector<Vec2>& v;
  double r;
  double tol;                // distances this close to r are r (rounding in the distance itself)
  ObstacleIndex near_edges;  // each edge's box widened by r: the edges a finger there may touch
  // The edges' unit outward normals, computed once where the locus is built (else on demand).
  std::vector<Vec2> normals{};
  std::size_t size() const { return v.size(); }
  Vec2 at(std::size_t i) const { return v[i % v.size()]; }
  Vec2 edge(std::size_t i) const { return at(i + 1) - at(i); }
  // The unit outward normal of edge i (the polygon counter-clockwise: the edge's right side).
  Vec2 outward(std::size_t i) const {
    if (!normals.empty()) return normals[i % normals.size()];
    const Vec2 e = edge(i);
    return (1 / norm(e)) * Vec2{e.y, -e.x};
  }
  bool convex(std::size_t j) const { return cross(edge(j + v.size() - 1), edge(j)) > 0; }
};

double squared_segment_distance(Vec2 q, Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  const double u = std::clamp(dot(q - a, d) / squared_norm(d), 0.0, 1.0);
  return squared_norm(q - (a + u * d));
}

// The edges whose widened boxes meet the box of corners lo and hi.
std::vector<int> edges_near(const LocusGeometry& p, Vec2 lo, Vec2 hi) {
  return p.near_edges.meeting({lo.x, lo.y, hi.x, hi.y});
}

// Whether a finger centred at q, at distance r from the feature of its candidate piece, lies on
// ∂(P ⊕ D_r): no edge nearer than r (of `near`, the edges whose widened boxes meet the
// candidate's box, which hold every edge that can be). It is then outside P too: the open disc about q holds no
// boundary point, so the segment from its contact to q, which leaves P at the contact (on the
// outer side of an edge, or in a convex vertex's normal cone), stays outside.
// `blocker` is the edge that last found a centre too near, tried first: the parts of one candidate
// are tested in order, and most of a blocked run is blocked by one edge (on a polygon with many
// edges within r of each other this saves nearly every distance).
bool free_centre(const LocusGeometry& p, Vec2 q, const std::vector<int>& near, int& blocker) {
  // Squared, without a square root per edge (r − tol > 0: the tolerance is far below r).
  const double least = (p.r - p.tol) * (p.r - p.tol);
  auto too_near = [&](int i) {
    return squared_segment_distance(q, p.at(static_cast<std::size_t>(i)), p.at(static_cast<std::size_t>(i) + 1)) <
           least;
  };
  if (blocker >= 0 && too_near(blocker)) return false;
  for (const int i : near)
    if (too_near(i)) {
      blocker = i;
      return false;
    }
  return true;
}

// The parameters u in (0, 1) where the segment a + u d meets the line through c with unit
// normal n, and the circle about c of radius r.
void line_meets(Vec2 a, Vec2 d, Vec2 c, Vec2 n, std::vector<double>& out) {
  const double den = dot(d, n);
  if (den != 0) out.push_back(dot(c - a, n) / den);
}
void circle_meets(Vec2 a, Vec2 d, Vec2 c, double r, std::vector<double>& out) {
  const Vec2 f = a - c;
  const double A = squared_norm(d), B = 2 * dot(f, d), C = squared_norm(f) - r * r, disc = B * B - 4 * A * C;
  if (disc < 0) return;
  out.push_back((-B - std::sqrt(disc)) / (2 * A));
  out.push_back((-B + std::sqrt(disc)) / (2 * A));
}
// The angles where the circle about o of radius r meets the line through c with unit normal n,
// and the circle about c of radius r.
void arc_line_meets(Vec2 o, double r, Vec2 c, Vec2 n, std::vector<double>& out) {
  // n · (o + r (cos φ, sin φ) − c) = 0:  r (n_x cos φ + n_y sin φ) = n · (c − o).
  const double k = dot(n, c - o) / r;
  if (std::fabs(k) > 1) return;
  const double base = std::atan2(n.y, n.x), spread = std::acos(k);
  out.push_back(base - spread);
  out.push_back(base + spread);
}
void arc_circle_meets(Vec2 o, double r, Vec2 c, std::vector<double>& out) {
  const Vec2 d = c - o;
  const double dist = norm(d);
  if (dist == 0 || dist > 2 * r) return;
  const double base = std::atan2(d.y, d.x), spread = std::acos(dist / (2 * r));
  out.push_back(base - spread);
  out.push_back(base + spread);
}

// The free parts of one candidate piece (an offset segment or a convex vertex's arc): its
// parameter range cut where it meets another edge's capsule boundary, each part kept when its
// middle is a free centre.
// Where along a segment candidate an edge can be nearer than r: between `lo` and `hi`.
struct Reach {
  double lo, hi;
  int edge;
};

// The edges whose reach holds a point, for points taken in increasing order: a sweep over the
// reaches sorted by their lower ends, the ones passed dropped. An edge kept past its reach only
// costs a distance (free_centre tests it and finds it far), so the active list is compacted only
// when some reach in it has ended, not at every point.
class NearSweep {
 public:
  explicit NearSweep(std::vector<Reach> reaches) : reaches_(std::move(reaches)) {
    std::sort(reaches_.begin(), reaches_.end(), [](const Reach& a, const Reach& b) { return a.lo < b.lo; });
  }
  // The edges whose reach holds u, and perhaps some whose reach ended before it (u no less than
  // at the previous call).
  const std::vector<int>& near_at(double u) {
    while (next_ < reaches_.size() && reaches_[next_].lo <= u) {
      const Reach& r = reaches_[next_++];
      active_.push_back(r);
      edges_.push_back(r.edge);
      earliest_end_ = std::min(earliest_end_, r.hi);
    }
    if (earliest_end_ < u) {
      active_.erase(std::remove_if(active_.begin(), active_.end(), [&](const Reach& r) { return r.hi < u; }),
                    active_.end());
      edges_.clear();
      earliest_end_ = std::numeric_limits<double>::infinity();
      for (const Reach& r : active_) {
        edges_.push_back(r.edge);
        earliest_end_ = std::min(earliest_end_, r.hi);
      }
    }
    return edges_;
  }

 private:
  std::vector<Reach> reaches_, active_;
  std::size_t next_ = 0;
  std::vector<int> edges_;
  double earliest_end_ = std::numeric_limits<double>::infinity();
};

std::vector<LocusPiece> free_parts(const LocusGeometry& p, LocusPiece candidate) {
  std::vector<double> cuts{candidate.from, candidate.to};
  // Only the edges near the candidate can cut it: its box (an arc's, its whole circle's).
  const bool segment = candidate.kind == LocusPiece::Kind::segment;
  const Vec2 c = p.at(candidate.feature), e = segment ? p.edge(candidate.feature) : Vec2{};
  const Vec2 shift = segment ? p.r * p.outward(candidate.feature) : Vec2{};
  const double reach = segment ? 0 : p.r;
  const Vec2 lo{std::min(c.x, c.x + e.x) + shift.x - reach, std::min(c.y, c.y + e.y) + shift.y - reach};
  const Vec2 hi{std::max(c.x, c.x + e.x) + shift.x + reach, std::max(c.y, c.y + e.y) + shift.y + reach};
  // They are also all the edges that can be nearer than r to a point of it.
  const std::vector<int> near_edges = edges_near(p, lo, hi);
  // On a segment, where each near edge can be closer than r: between the least and the greatest
  // of its crossings (the capsule about the edge is convex, and its boundary's crossings are
  // among them); a part's midpoint is tested against those edges alone (near_at), which keeps
  // a long edge with thousands of neighbours from being quadratic.
  std::vector<Reach> reaches;
  std::vector<double> at;  // one edge's crossings, the buffer reused
  for (const int near : near_edges) {
    const std::size_t k = static_cast<std::size_t>(near);
    const Vec2 a = p.at(k), b = p.at(k + 1), n = p.outward(k);
    at.clear();
    if (candidate.kind == LocusPiece::Kind::segment) {
      const Vec2 s = p.at(candidate.feature) + p.r * p.outward(candidate.feature);
      const Vec2 d = p.edge(candidate.feature);
      line_meets(s, d, a + p.r * n, n, at);
      line_meets(s, d, a - p.r * n, n, at);
      circle_meets(s, d, a, p.r, at);
      circle_meets(s, d, b, p.r, at);
      if (!at.empty())
        reaches.push_back({*std::min_element(at.begin(), at.end()), *std::max_element(at.begin(), at.end()), near});
    } else {
      const Vec2 o = p.at(candidate.feature);
      // An edge farther than 2r from the vertex is farther than r from all of its arc.
      if (squared_segment_distance(o, a, b) > 4 * p.r * p.r + p.tol) continue;
      arc_line_meets(o, p.r, a + p.r * n, n, at);
      arc_line_meets(o, p.r, a - p.r * n, n, at);
      arc_circle_meets(o, p.r, a, at);
      arc_circle_meets(o, p.r, b, at);
      // Angles into the arc's own turn [from, from + 2π).
      for (double& phi : at) phi = candidate.from + std::fmod(std::fmod(phi - candidate.from, kTwoPi) + kTwoPi, kTwoPi);
    }
    for (const double u : at)
      if (u > candidate.from && u < candidate.to) cuts.push_back(u);
  }
  std::sort(cuts.begin(), cuts.end());
  NearSweep sweep(std::move(reaches));
  std::vector<LocusPiece> parts;
  int blocker = -1;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    LocusPiece part = candidate;
    part.from = cuts[k], part.to = cuts[k + 1];
    if (part.to - part.from <= 0) continue;
    const double mid = (part.from + part.to) / 2;
    if (!free_centre(p, locus_point(p.v, p.r, part, mid), segment ? sweep.near_at(mid) : near_edges, blocker)) continue;
    // Consecutive free parts of one candidate are one piece.
    if (!parts.empty() && parts.back().to == part.from)
      parts.back().to = part.to;
    else
      parts.push_back(part);
  }
  for (LocusPiece& part : parts) {
    part.start = locus_point(p.v, p.r, part, part.from);
    part.end = locus_point(p.v, p.r, part, part.to);
    part.length = part.kind == LocusPiece::Kind::arc ? p.r * (part.to - part.from)
                                                     : (part.to - part.from) * norm(p.edge(part.feature));
  }
  return parts;
}

// The closed chains the free parts make, each part followed by the one starting where it ends.
std::vector<std::vector<LocusPiece>> chains(std::vector<LocusPiece> parts, double tol) {
  std::vector<std::vector<LocusPiece>> out;
  std::vector<bool> used(parts.size(), false);
  std::vector<std::size_t> by_x(parts.size());
  for (std::size_t k = 0; k < parts.size(); ++k) by_x[k] = k;
  std::sort(by_x.begin(), by_x.end(),
            [&](std::size_t a, std::size_t b) { return parts[a].start.x < parts[b].start.x; });
  for (std::size_t first = 0; first < parts.size(); ++first) {
    if (used[first]) continue;
    std::vector<LocusPiece> chain{parts[first]};
    used[first] = true;
    for (;;) {
      std::optional<std::size_t> next;
      double best = tol;
      const Vec2 end = chain.back().end;
      // The starts within tol of the end in x, by binary search over the starts sorted by x.
      auto k = std::lower_bound(by_x.begin(), by_x.end(), end.x - tol,
                                [&](std::size_t a, double x) { return parts[a].start.x < x; });
      for (; k != by_x.end() && parts[*k].start.x <= end.x + tol; ++k)
        if (!used[*k] && norm(parts[*k].start - end) <= best) best = norm(parts[*k].start - end), next = *k;
      if (!next) break;
      used[*next] = true;
      chain.push_back(parts[*next]);
    }
    out.push_back(std::move(chain));
  }
  return out;
}

double twice_area(const std::vector<LocusPiece>& chain) {
  double a = 0;
  for (const LocusPiece& piece : chain) a += cross(piece.start, piece.end);
  return a;
}

}  // namespace

Vec2 locus_point(const std::vector<Vec2>& vertices, double r, const LocusPiece& piece, double at) {
  const LocusGeometry p{vertices, r, 0, {}};
  if (piece.kind == LocusPiece::Kind::segment)
    return p.at(piece.feature) + at * p.edge(piece.feature) + r * p.outward(piece.feature);
  return p.at(piece.feature) + r * Vec2{std::cos(at), std::sin(at)};
}

namespace {

// The contact of a finger centred at `centre` on piece `p`: the foot on its edge, or its vertex.
LocusContact piece_contact(const std::vector<Vec2>& vertices, double r, const LocusPiece& p, Vec2 centre) {
  const Vec2 point = p.kind == LocusPiece::Kind::arc
                         ? vertices[p.feature]
                         : centre - r * LocusGeometry{vertices, r, 0, {}}.outward(p.feature);
  return {point, (1 / r) * (point - centre)};
}

}  // namespace

LocusState locus_state(const std::vector<Vec2>& vertices, double r, const FingerLocus& locus, double s) {
  double remaining = std::clamp(s, 0.0, 1.0) * locus.length;
  std::size_t k = 0;
  while (k + 1 < locus.pieces.size() && remaining >= locus.pieces[k].length) remaining -= locus.pieces[k].length, ++k;
  const LocusPiece& piece = locus.pieces[k];
  const double along = std::min(remaining / piece.length, 1.0);
  LocusState st;
  st.piece = k;
  st.centre = locus_point(vertices, r, piece, piece.from + along * (piece.to - piece.from));
  st.contacts.push_back(piece_contact(vertices, r, piece, st.centre));
  return st;
}

std::vector<double> notch_parameters(const FingerLocus& locus) {
  std::vector<double> start(locus.pieces.size());
  double at = 0;
  for (std::size_t k = 0; k < locus.pieces.size(); ++k) {
    start[k] = at / locus.length;
    at += locus.pieces[k].length;
  }
  std::vector<double> out;
  for (const std::size_t k : locus.notches) out.push_back(start[k]);
  return out;
}

LocusState notch_state(const std::vector<Vec2>& vertices, double r, const FingerLocus& locus, std::size_t notch) {
  const std::size_t k = locus.notches.at(notch);
  const LocusPiece& piece = locus.pieces[k];
  const LocusPiece& before = locus.pieces[(k + locus.pieces.size() - 1) % locus.pieces.size()];
  LocusState st;
  st.piece = k;
  st.centre = piece.start;
  st.contacts = {piece_contact(vertices, r, before, st.centre), piece_contact(vertices, r, piece, st.centre)};
  return st;
}

LocusGrasp locus_grasp(const std::vector<Vec2>& vertices, double r, const FingerLocus& locus,
                       const std::array<double, 4>& s) {
  std::vector<Wrench> wrenches;
  std::array<Vec2, 4> centres;
  for (std::size_t i = 0; i < 4; ++i) {
    const LocusState st = locus_state(vertices, r, locus, s[i]);
    centres[i] = st.centre;
    for (const LocusContact& c : st.contacts)
      wrenches.push_back(make_wrench(c.point.x, c.point.y, c.normal.x, c.normal.y));
  }
  LocusGrasp out;
  out.contacts = wrenches.size();
  out.form_closure = positive_span(wrenches).spans;
  out.feasible = true;
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = i + 1; j < 4; ++j) out.feasible = out.feasible && norm(centres[i] - centres[j]) > 2 * r;
  return out;
}

FingerLocus finger_locus(const std::vector<Vec2>& vertices, double r) {
  double size = 0;
  for (const Vec2& v : vertices) size = std::max({size, std::fabs(v.x), std::fabs(v.y)});
  // A free centre may be nearer than r by rounding only (10^-12 of the size: an arc's points
  // are r from its vertex's edges exactly); ends of pieces meet within 10^-7 of it, the slack of
  // a cut where two offsets cross at a shallow angle.
  const double tol = 1e-12 * (size + r);
  const std::size_t n = vertices.size();
  std::vector<std::array<double, 4>> boxes;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = vertices[i], b = vertices[(i + 1) % n];
    const double w = r + tol;
    boxes.push_back({std::min(a.x, b.x) - w, std::min(a.y, b.y) - w, std::max(a.x, b.x) + w, std::max(a.y, b.y) + w});
  }
  LocusGeometry p{vertices, r, tol, ObstacleIndex(boxes)};
  std::vector<Vec2> normals;
  for (std::size_t i = 0; i < n; ++i) normals.push_back(p.outward(i));
  p.normals = std::move(normals);
  std::vector<LocusPiece> parts;
  for (std::size_t i = 0; i < n; ++i) {
    for (const LocusPiece& part : free_parts(p, {LocusPiece::Kind::segment, i, 0, 1, {}, {}, 0})) parts.push_back(part);
    const std::size_t j = (i + 1) % n;  // the arc at the edge's end vertex, from its normal to the next
    if (!p.convex(j)) continue;
    const Vec2 from = p.outward(i), to = p.outward(j);
    const double start = std::atan2(from.y, from.x);
    const double turn = std::atan2(cross(from, to), dot(from, to));
    for (const LocusPiece& part : free_parts(p, {LocusPiece::Kind::arc, j, start, start + turn, {}, {}, 0}))
      parts.push_back(part);
  }
  // Γ is the chain that turns counter-clockwise round everything (the holes' chains turn the
  // other way, or enclose less): the one of greatest signed area.
  std::vector<std::vector<LocusPiece>> all = chains(std::move(parts), 1e5 * p.tol);
  FingerLocus locus;
  if (all.empty()) return locus;
  std::vector<LocusPiece>& outer = *std::max_element(
      all.begin(), all.end(), [](const auto& a, const auto& b) { return twice_area(a) < twice_area(b); });
  // From the origin: the segment piece of the lowest edge, at its smallest λ; where no offset
  // segment reaches Γ (a star whose pockets are all closed), the arc piece of the lowest vertex,
  // at its smallest angle (docs/model.md §3's note on simple polygons).
  std::size_t origin = 0;
  for (std::size_t k = 0; k < outer.size(); ++k) {
    const LocusPiece &c = outer[k], &o = outer[origin];
    const bool c_segment = c.kind == LocusPiece::Kind::segment, o_segment = o.kind == LocusPiece::Kind::segment;
    if (c_segment != o_segment ? c_segment : c.feature < o.feature || (c.feature == o.feature && c.from < o.from))
      origin = k;
  }
  std::rotate(outer.begin(), outer.begin() + static_cast<long>(origin), outer.end());
  // Closed, or double precision lost the curve (edges at angles too shallow for it): said, not
  // half a locus returned. (Never seen on 16,000 random simple polygons at radii 0.005-0.7.)
  if (norm(outer.front().start - outer.back().end) > 1e5 * p.tol)
    throw InputError(
        "polygon: its finger locus could not be traced in double precision (two edges at too shallow "
        "an angle?)");
  locus.pieces = std::move(outer);
  for (std::size_t k = 0; k < locus.pieces.size(); ++k) {
    locus.length += locus.pieces[k].length;
    // A corner: the incoming and outgoing directions differ (segments and arcs meet tangentially
    // only where the arc continues its own edge's offset).
    const LocusPiece& before = locus.pieces[(k + locus.pieces.size() - 1) % locus.pieces.size()];
    const LocusPiece& piece = locus.pieces[k];
    auto direction = [&](const LocusPiece& q, bool at_end) {
      if (q.kind == LocusPiece::Kind::segment) {
        const Vec2 e = p.edge(q.feature);
        return (1 / norm(e)) * e;
      }
      const double phi = at_end ? q.to : q.from;
      return Vec2{-std::sin(phi), std::cos(phi)};
    };
    if (std::fabs(cross(direction(before, true), direction(piece, false))) > 1e-7) locus.notches.push_back(k);
  }
  return locus;
}

std::string locus_miss(const std::vector<Vec2>& vertices, double r, Vec2 centre) {
  const std::size_t n = vertices.size();
  double nearest = std::numeric_limits<double>::infinity();
  std::string what;
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 a = vertices[k], e = vertices[(k + 1) % n] - a;
    const double t = std::clamp(dot(centre - a, e) / dot(e, e), 0.0, 1.0);
    const double d = norm(centre - (a + t * e));
    if (d >= nearest) continue;
    nearest = d;
    // The foot at an end is the vertex there.
    what = t <= 0   ? "vertex " + std::to_string(k)
           : t >= 1 ? "vertex " + std::to_string((k + 1) % n)
                    : "edge " + std::to_string(k);
  }
  if (nearest < r * (1 - 1e-9)) return "its disc would overlap " + what;
  return "it lies in a pocket closed at this radius (its disc fits there but cannot get out)";
}

}  // namespace regrasp
