// Whether the grasped body — the simple polygon and its four finger discs at a placement — meets
// an obstacle or the workspace's boundary (docs/model.md §10: closed sets, touching counts), written once
// for any number type: doubles for the sampled backend, rigorous enclosures for the exact one.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <vector>

#include "regrasp/decide/answers.hpp"
#include "regrasp/model/form_closure.hpp"
#include "regrasp/model/problem.hpp"
#include "regrasp/model/rational.hpp"
#include "regrasp/model/environment.hpp"
#include "regrasp/model/placement.hpp"

namespace regrasp {

/// A body in some number type: the polygon's vertices (counter-clockwise) and the disc centres.
template <class Num>
struct BodyGeometry {
  using Point = std::array<Num, 2>;
  std::vector<Point> polygon;
  std::array<Point, 4> centres;
  Num radius, squared_radius;
};

/// Three-valued answers of the predicates: an enclosure may not settle a sign.
enum class Truth { no, yes, undecided };

/// What the predicates need of a number type `Num` and its arithmetic `Arith`: ring operations
/// on Num; `of`, the exact rational's value (an enclosure of it); `sign`, the Sign it certifies
/// (form_closure.hpp: `undecided` when not settled); and `bounds`, rigorous lower and upper
/// double bounds.
/// Doubles (with signs taken as settled), double intervals and Arb balls model it.
template <class Arith, class Num>
concept CollisionArithmetic = requires(const Arith& a, const Num& x, const Rational& q) {
  { x + x } -> std::convertible_to<Num>;
  { x - x } -> std::convertible_to<Num>;
  { x* x } -> std::convertible_to<Num>;
  { a.of(q) } -> std::convertible_to<Num>;
  { a.sign(x) } -> std::same_as<Sign>;
  { a.bounds(x) } -> std::convertible_to<std::array<double, 2>>;
};

/// The body against the environment. A certain collision anywhere gives `collides` (the first
/// found, in the order: boundary, then each obstacle; within each the polygon, then fingers
/// 0–3); else any unsettled predicate gives `undecided`; else `free`
/// (proofs/body_collision.md).
template <class Num, class Arith>
requires CollisionArithmetic<Arith, Num> CollisionAnswer body_collision(const BodyGeometry<Num>& body,
                                                                        const Environment& env, const Arith& a);

/// The question in double precision (the thesis's way, and what the sampled backend answers):
/// the body placed by place_body, every predicate evaluated in doubles.
CollisionAnswer double_body_collision(const Problem& problem, const Environment& environment,
                                      const Placement& placement, const std::array<double, 4>& fingers);

}  // namespace regrasp

#include "regrasp/decide/detail/body_collision_impl.hpp"
