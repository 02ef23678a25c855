// Γ certified from the double construction's proposal (certified_locus.hpp,
// proofs/finger_locus.md, "The certificate").
#include "certified_locus.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "interval_filter.hpp"
#include "regrasp/model/obstacle_index.hpp"

namespace regrasp::exact {
namespace {

BallPoint minus(const BallPoint& a, const BallPoint& b) { return {a.x - b.x, a.y - b.y}; }
Ball dot(const BallPoint& a, const BallPoint& b) { return a.x * b.x + a.y * b.y; }
Ball cross(const BallPoint& a, const BallPoint& b) { return a.x * b.y - a.y * b.x; }

// The polygon in balls at one precision, and the points of its offset features: c(λ) on S_i,
// c(φ) on A_j (φ the angle from o_{j−1}), with their derivatives and inverses.
class LocusBalls {
 public:
  LocusBalls(const Polygon& polygon, const Rational& squared_radius, slong precision)
      : prec(precision), n(polygon.size()), r2(Ball::of(squared_radius, precision)), r(sqrt(r2, precision)) {
    for (std::size_t i = 0; i < n; ++i) {
      const RationalPoint& a = polygon.exact_vertex(i);
      const RationalPoint& b = polygon.exact_vertex((i + 1) % n);
      vertex.push_back({Ball::of(a.x, prec), Ball::of(a.y, prec)});
      edge.push_back({Ball::of(Rational(b.x - a.x), prec), Ball::of(Rational(b.y - a.y), prec)});
      edge_length.push_back(sqrt(dot(edge[i], edge[i]), prec));
      outward.push_back({div(edge[i].y, edge_length[i], prec), div(neg(edge[i].x), edge_length[i], prec)});
      convex.push_back(orientation(polygon.exact_vertex((i + n - 1) % n), a, b) > 0);
    }
  }
  BallPoint centre(TouchedFeature f, const Ball& x) const {
    if (f.edge) {
      const std::size_t i = f.index;
      return {vertex[i].x + x * edge[i].x + r * outward[i].x, vertex[i].y + x * edge[i].y + r * outward[i].y};
    }
    const BallPoint u = direction(f.index, x);
    return {vertex[f.index].x + r * u.x, vertex[f.index].y + r * u.y};
  }
  // dc/dx: e_i on a segment, r times u turned a quarter on an arc.
  BallPoint velocity(TouchedFeature f, const Ball& x) const {
    if (f.edge) return edge[f.index];
    const BallPoint u = direction(f.index, x);
    return {neg(r * u.y), r * u.x};
  }
  // λ or φ of a point c of the feature's offset.
  Ball parameter(TouchedFeature f, const BallPoint& c) const {
    const BallPoint w = minus(c, vertex[f.index]);
    if (f.edge) return div(dot(w, edge[f.index]), dot(edge[f.index], edge[f.index]), prec);
    const BallPoint& o = outward[(f.index + n - 1) % n];
    return atan2(cross(o, w), dot(o, w), prec);
  }
  // β_j, the angle of the whole arc A_j, from o_{j−1} to o_j.
  Ball full_turn(std::size_t j) const {
    const BallPoint &a = outward[(j + n - 1) % n], &b = outward[j];
    return atan2(cross(a, b), dot(a, b), prec);
  }
  // Arc length per unit of the parameter.
  const Ball& scale(TouchedFeature f) const { return f.edge ? edge_length[f.index] : r; }

  slong prec;
  std::size_t n;
  Ball r2, r;
  std::vector<BallPoint> vertex, edge, outward;  // v_i, e_i, the unit o_i
  std::vector<Ball> edge_length;
  std::vector<bool> convex;

 private:
  // The unit vector at angle φ from o_{j−1}, counter-clockwise.
  BallPoint direction(std::size_t j, const Ball& phi) const {
    Ball s, c;
    sin_cos(s, c, phi, prec);
    const BallPoint& o = outward[(j + n - 1) % n];
    return {c * o.x - s * o.y, s * o.x + c * o.y};
  }
};

TouchedFeature feature_of(const LocusPiece& p) { return {p.kind == LocusPiece::Kind::segment, p.feature}; }

// The ends of piece k and k − 1 where they meet: at a notch, the certified isolated corner of the
// two features; else a smooth junction S_i → A_{i+1} (λ = 1, φ = 0) or A_j → S_j (φ = β_j, λ = 0).
// The edges' boxes widened by w (r and a margin that covers the doubles' distance from the exact
// vertices and the proposal's from the true points), indexed: an edge whose box misses a point's
// (or a piece's) is farther than r from it.
ObstacleIndex widened_edges(const LocusBalls& g, double w) {
  std::vector<std::array<double, 4>> boxes;
  for (std::size_t i = 0; i < g.n; ++i) {
    const double ax = g.vertex[i].x.mid(), ay = g.vertex[i].y.mid();
    const double bx = g.vertex[(i + 1) % g.n].x.mid(), by = g.vertex[(i + 1) % g.n].y.mid();
    boxes.push_back({std::min(ax, bx) - w, std::min(ay, by) - w, std::max(ax, bx) + w, std::max(ay, by) + w});
  }
  return ObstacleIndex(boxes);
}

std::string certify_junction(const LocusBalls& g, const Polygon& polygon, const Rational& squared_radius,
                             const FingerLocus& proposed, std::size_t k, std::vector<CertifiedPiece>& pieces,
                             const ObstacleIndex& edges) {
  const std::size_t count = pieces.size(), before = (k + count - 1) % count;
  CertifiedPiece &prev = pieces[before], &cur = pieces[k];
  const std::string where = "the junction of pieces " + std::to_string(before) + " and " + std::to_string(k);
  if (cur.notch) {
    const auto c = junction_centre(polygon.exact_vertices(), squared_radius, prev.feature, cur.feature,
                                   proposed.pieces[k].start, g.prec);
    if (!c) return where + ": the two features' offsets touch, or do not meet";
    const double x = c->x.mid(), y = c->y.mid();
    const std::vector<int> near = edges.meeting({x, y, x, y});
    if (!notch_is_isolated(polygon.exact_vertices(), squared_radius, *c, {prev.feature, cur.feature}, g.prec, &near))
      return where + ": a third feature may be r away (a mouth exactly 2r wide?)";
    prev.to = g.parameter(prev.feature, *c);
    cur.from = g.parameter(cur.feature, *c);
    prev.end = cur.start = *c;
    return "";
  }
  if (prev.feature.edge && !cur.feature.edge && cur.feature.index == (prev.feature.index + 1) % g.n)
    prev.to = Ball(1);
  else if (!prev.feature.edge && cur.feature.edge && cur.feature.index == prev.feature.index)
    prev.to = g.full_turn(prev.feature.index);
  else
    return where + ": neither a notch nor a smooth junction";
  cur.from = Ball(0);
  prev.end = g.centre(prev.feature, prev.to);
  cur.start = g.centre(cur.feature, cur.from);
  return "";
}

// Whether edge k is within r of a point of the piece at a notch end: the other feature there is
// edge k, or a vertex of it.
bool touches(const TouchedFeature& other, std::size_t k, std::size_t n) {
  return other.edge ? other.index == k : other.index == k || other.index == (k + 1) % n;
}

// The range [x0, x1] of the piece lies in the disc about its middle point of radius half its
// length; that disc is farther than r from edge k.
bool disc_clears(const LocusBalls& g, const CertifiedPiece& piece, std::size_t k, const Ball& x0, const Ball& x1) {
  const Ball mid = div(x0 + x1, Ball(2), g.prec);
  const Ball half = div((x1 - x0) * g.scale(piece.feature), Ball(2), g.prec);
  const Ball d2 = squared_distance_below(g.centre(piece.feature, mid), g.vertex[k], g.vertex[(k + 1) % g.n], g.prec);
  return (sqrt(d2, g.prec) - half - g.r).positive();
}

// From a notch end where the disc touches `other` (edge k, or a vertex w of it), the distance to
// edge k grows over all of [x0, x1]: to edge k's line (which bounds the distance to the edge from
// below), or to w while the foot on edge k's line stays beyond w (so w is the nearest point).
// `at_start`: the notch is at x0 (the distance must grow with x), else at x1.
bool leaves_the_touch(const LocusBalls& g, const CertifiedPiece& piece, std::size_t k, const Ball& x0, const Ball& x1,
                      const TouchedFeature& other, bool at_start) {
  const Ball x = hull(x0, x1, g.prec);
  const BallPoint v = g.velocity(piece.feature, x);
  const auto grows = [&](const Ball& rate) { return at_start ? rate.positive() : rate.negative(); };
  if (other.edge) return grows(dot(v, BallPoint{g.edge[k].y, neg(g.edge[k].x)}));
  const std::size_t w = other.index, z = w == k ? (k + 1) % g.n : k;
  const BallPoint from_w = minus(g.centre(piece.feature, x), g.vertex[w]);
  return grows(dot(from_w, v)) && dot(from_w, minus(g.vertex[z], g.vertex[w])).negative();
}

constexpr int kMaxDepth = 48;

// The polygon's vertices, edge vectors, edge lengths, unit outward normals and r in double
// intervals (CGAL's Interval_nt, rounding upward), enclosing the balls of one LocusBalls: a first
// test of a piece's clearance that settles most edges without ball arithmetic (a piece of a long
// edge, or an arc where many spikes lie within 2r, may have hundreds or thousands within its box).
// An arc is halved by its directions, not its angles: the unit direction half-way between two is
// their normalised sum, so no sine or cosine is needed.
struct IntervalEdges {
  using Point = std::array<Interval, 2>;
  std::vector<Point> vertex, edge, outward;
  std::vector<Interval> edge_length;
  Interval r;

  explicit IntervalEdges(const LocusBalls& g) : r(of(g.r)) {
    for (std::size_t i = 0; i < g.n; ++i) {
      vertex.push_back(of(g.vertex[i]));
      edge.push_back(of(g.edge[i]));
      outward.push_back(of(g.outward[i]));
      edge_length.push_back(of(g.edge_length[i]));
    }
  }
  static Interval of(const Ball& b) { return Interval(b.lower(), b.upper()); }
  static Point of(const BallPoint& p) { return {of(p.x), of(p.y)}; }

  // A lower bound of the squared distance from q to edge k (squared_distance_below's rule).
  Interval squared_distance_below(const Point& q, std::size_t k) const {
    const Point& a = vertex[k];
    const Point& d = edge[k];
    const Point f{q[0] - a[0], q[1] - a[1]};
    const Interval d2 = d[0] * d[0] + d[1] * d[1], along = f[0] * d[0] + f[1] * d[1];
    const bool before = along.sup()<0, after = (along - d2).inf()> 0;
    if (before || after) {
      const Point& end = before ? a : vertex[(k + 1) % vertex.size()];
      const Interval ex = q[0] - end[0], ey = q[1] - end[1];
      return ex * ex + ey * ey;
    }
    const Interval c = f[0] * d[1] - f[1] * d[0];
    return c * c / d2;
  }

  // Every point of segment piece i's range [x0, x1] certainly farther than r from edge k, by
  // the disc about its midpoint (disc_clears), halving the range up to `depth` times.
  bool clears(std::size_t i, std::size_t k, const Interval& x0, const Interval& x1, int depth) const {
    const Interval mid = (x0 + x1) / 2, half = (x1 - x0) / 2 * edge_length[i];
    const Point c{vertex[i][0] + mid * edge[i][0] + r * outward[i][0],
                  vertex[i][1] + mid * edge[i][1] + r * outward[i][1]};
    const Interval reach = half + r;
    if (reach.inf() >= 0 && squared_distance_below(c, k).inf() > (reach * reach).sup()) return true;
    return depth > 0 && clears(i, k, x0, mid, depth - 1) && clears(i, k, mid, x1, depth - 1);
  }

  // Every point of the arc about vertex j from unit direction a to unit direction b (turning by
  // less than π) certainly farther than r from edge k. The arc lies in the disc about its chord's
  // midpoint of radius half the chord (the distance from that midpoint to an arc point grows
  // towards the ends, where it is half the chord), so that disc farther than r from edge k is
  // enough; else the halves, up to `depth` times.
  bool clears_arc(std::size_t j, std::size_t k, const Point& a, const Point& b, int depth) const {
    const Point m{vertex[j][0] + r * (a[0] + b[0]) / 2, vertex[j][1] + r * (a[1] + b[1]) / 2};
    const Interval cx = a[0] - b[0], cy = a[1] - b[1];
    const Interval reach = r * CGAL::sqrt(cx * cx + cy * cy) / 2 + r;
    if (reach.inf() >= 0 && squared_distance_below(m, k).inf() > (reach * reach).sup()) return true;
    if (depth == 0) return false;
    const Interval sx = a[0] + b[0], sy = a[1] + b[1], length = CGAL::sqrt(sx * sx + sy * sy);
    if (length.inf() <= 0) return false;
    const Point half{sx / length, sy / length};
    return clears_arc(j, k, a, half, depth - 1) && clears_arc(j, k, half, b, depth - 1);
  }
  // The unit direction from vertex j to a centre on its arc.
  Point direction(std::size_t j, const BallPoint& centre) const {
    const Point c = of(centre);
    return {(c[0] - vertex[j][0]) / r, (c[1] - vertex[j][1]) / r};
  }
};

// Every point of the piece's range [x0, x1] is farther than r from edge k, but at a notch end
// where k is touched (`at_start`, `at_end`: the other feature there, or null).
bool clears_edge(const LocusBalls& g, const CertifiedPiece& piece, std::size_t k, const Ball& x0, const Ball& x1,
                 const TouchedFeature* at_start, const TouchedFeature* at_end, int depth) {
  if (!at_start && !at_end && disc_clears(g, piece, k, x0, x1)) return true;
  if (at_start && !at_end && leaves_the_touch(g, piece, k, x0, x1, *at_start, true)) return true;
  if (at_end && !at_start && leaves_the_touch(g, piece, k, x0, x1, *at_end, false)) return true;
  if (depth == kMaxDepth) return false;
  const Ball mid = div(x0 + x1, Ball(2), g.prec);
  return clears_edge(g, piece, k, x0, mid, at_start, nullptr, depth + 1) &&
         clears_edge(g, piece, k, mid, x1, nullptr, at_end, depth + 1);
}

// The edges that the piece's own contact makes r away without another contact: its own edge, and
// a neighbouring edge across a convex vertex it shares (proofs/finger_locus.md, the certificate, 2).
bool own_edge(const LocusBalls& g, const TouchedFeature& f, std::size_t k) {
  const std::size_t n = g.n;
  if (!f.edge) return k == f.index || k == (f.index + n - 1) % n;
  return k == f.index || (k == (f.index + n - 1) % n && g.convex[f.index]) ||
         (k == (f.index + 1) % n && g.convex[(f.index + 1) % n]);
}

// Every piece at distance at least r from every edge: edges whose boxes widened by r cannot reach
// the piece's are skipped (`margin` covers the double proposal's distance from the true ends).
std::string certify_clearance(const LocusBalls& g, const FingerLocus& proposed,
                              const std::vector<CertifiedPiece>& pieces, double r, double margin) {
  const std::size_t n = g.n;
  const ObstacleIndex index = widened_edges(g, r + margin);
  const IntervalEdges fast(g);
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const CertifiedPiece& piece = pieces[k];
    const LocusPiece& p = proposed.pieces[k];
    std::array<double, 4> box{std::min(p.start.x, p.end.x), std::min(p.start.y, p.end.y), std::max(p.start.x, p.end.x),
                              std::max(p.start.y, p.end.y)};
    if (!piece.feature.edge) {
      const double vx = g.vertex[p.feature].x.mid(), vy = g.vertex[p.feature].y.mid();
      box = {vx - r, vy - r, vx + r, vy + r};
    }
    box = {box[0] - margin, box[1] - margin, box[2] + margin, box[3] + margin};
    const CertifiedPiece& next = pieces[(k + 1) % pieces.size()];
    const TouchedFeature* before = piece.notch ? &pieces[(k + pieces.size() - 1) % pieces.size()].feature : nullptr;
    const TouchedFeature* after = next.notch ? &next.feature : nullptr;
    // The piece's range in intervals, once: λ on a segment, the end directions on an arc.
    const std::size_t i = piece.feature.index;
    IntervalEdges::Point from, to;
    {
      CGAL::Protect_FPU_rounding<true> upward;
      from =
          piece.feature.edge ? IntervalEdges::Point{IntervalEdges::of(piece.from), 0} : fast.direction(i, piece.start);
      to = piece.feature.edge ? IntervalEdges::Point{IntervalEdges::of(piece.to), 0} : fast.direction(i, piece.end);
    }
    for (const int e : index.meeting(box)) {
      const auto edge = static_cast<std::size_t>(e);
      if (own_edge(g, piece.feature, edge)) continue;
      const TouchedFeature* at_start = before && touches(*before, edge, n) ? before : nullptr;
      const TouchedFeature* at_end = after && touches(*after, edge, n) ? after : nullptr;
      if (!at_start && !at_end) {
        CGAL::Protect_FPU_rounding<true> upward;
        if (piece.feature.edge ? fast.clears(i, edge, from[0], to[0], 12) : fast.clears_arc(i, edge, from, to, 12))
          continue;
      }
      if (!clears_edge(g, piece, edge, piece.from, piece.to, at_start, at_end, 0))
        return "piece " + std::to_string(k) + " may come nearer than r to edge " + std::to_string(edge);
    }
  }
  return "";
}

// The chain's signed area (the shoelace formula over the pieces' ends, with each arc's circular
// segment): positive for the outer boundary, negative for a hole's.
Ball signed_area(const LocusBalls& g, const std::vector<CertifiedPiece>& pieces) {
  Ball twice(0);
  for (const CertifiedPiece& p : pieces) {
    twice = twice + cross(p.start, p.end);
    if (p.feature.edge) continue;
    Ball s, c;
    const Ball theta = p.to - p.from;
    sin_cos(s, c, theta, g.prec);
    twice = twice + g.r2 * (theta - s);
  }
  return twice;
}

// No two pieces share a point but consecutive ones' ends: pieces of one feature, in the order of
// their parameters, each ending before the next starts (so the chain goes round once).
bool pieces_apart(const std::vector<CertifiedPiece>& pieces) {
  std::vector<const CertifiedPiece*> order;
  for (const CertifiedPiece& p : pieces) order.push_back(&p);
  std::sort(order.begin(), order.end(), [](const CertifiedPiece* a, const CertifiedPiece* b) {
    if (a->feature.edge != b->feature.edge) return a->feature.edge;
    if (a->feature.index != b->feature.index) return a->feature.index < b->feature.index;
    return a->from.mid() < b->from.mid();
  });
  for (std::size_t k = 1; k < order.size(); ++k)
    if (order[k]->feature == order[k - 1]->feature && !(order[k]->from - order[k - 1]->to).positive()) return false;
  return true;
}

// docs/model.md §11's origin: the first piece is on the offset segment of the lowest-numbered
// edge that has a piece, at the smallest λ; where no segment has one, on the arc of the
// lowest-numbered vertex, at the smallest angle.
bool starts_at_the_origin(const std::vector<CertifiedPiece>& pieces) {
  const CertifiedPiece& first = pieces.front();
  for (std::size_t k = 1; k < pieces.size(); ++k) {
    const CertifiedPiece& p = pieces[k];
    if (p.feature.edge != first.feature.edge) {
      if (p.feature.edge) return false;
      continue;
    }
    if (p.feature.index > first.feature.index) continue;
    if (p.feature.index < first.feature.index || !(p.from - first.from).positive()) return false;
  }
  return true;
}

}  // namespace

LocusCertification certify_locus(const Polygon& polygon, const Rational& squared_radius, const FingerLocus& proposed,
                                 slong prec) {
  LocusCertification out;
  if (proposed.pieces.empty()) return {std::nullopt, "no pieces proposed"};
  const LocusBalls g(polygon, squared_radius, prec);
  std::vector<CertifiedPiece> pieces(proposed.pieces.size());
  for (std::size_t k = 0; k < pieces.size(); ++k) pieces[k].feature = feature_of(proposed.pieces[k]);
  for (std::size_t k : proposed.notches) pieces[k].notch = true;
  double size = g.r.upper();
  for (const BallPoint& v : g.vertex) size = std::max({size, std::fabs(v.x.mid()), std::fabs(v.y.mid())});
  const double margin = 1e-5 * size;
  const ObstacleIndex edges = widened_edges(g, g.r.upper() + margin);
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    std::string failure = certify_junction(g, polygon, squared_radius, proposed, k, pieces, edges);
    if (!failure.empty()) return {std::nullopt, failure};
    const Vec2 at = proposed.pieces[k].start;
    if (std::hypot(pieces[k].start.x.mid() - at.x, pieces[k].start.y.mid() - at.y) > margin / 2)
      return {std::nullopt, "piece " + std::to_string(k) + " starts elsewhere than proposed"};
  }
  CertifiedLocus locus;
  locus.length = Ball(0);
  for (CertifiedPiece& p : pieces) {
    p.length = (p.to - p.from) * g.scale(p.feature);
    if (!p.length.positive()) return {std::nullopt, "a piece of no certain length"};
    locus.length = locus.length + p.length;
  }
  if (std::string failure = certify_clearance(g, proposed, pieces, g.r.upper(), margin); !failure.empty())
    return {std::nullopt, failure};
  if (!pieces_apart(pieces)) return {std::nullopt, "two pieces may overlap"};
  if (!signed_area(g, pieces).positive()) return {std::nullopt, "the chain is not certainly the outer boundary"};
  if (!starts_at_the_origin(pieces)) return {std::nullopt, "the first piece is not certainly the origin's"};
  locus.pieces = std::move(pieces);
  out.locus = std::move(locus);
  return out;
}

}  // namespace regrasp::exact
