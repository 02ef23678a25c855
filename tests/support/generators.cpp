#include "generators.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "regrasp/model/input_error.hpp"
#include "regrasp/io/json_format.hpp"

namespace regrasp {

void showValue(const FingerParameter& s, std::ostream& os) { os << to_string(s.exact); }

namespace test {
namespace {

// The convex hull of integer points (Andrew's monotone chain, exact), without collinear points.
std::vector<RationalPoint> hull(std::vector<RationalPoint> p) {
  std::sort(p.begin(), p.end(),
            [](const RationalPoint& a, const RationalPoint& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  p.erase(std::unique(p.begin(), p.end(),
                      [](const RationalPoint& a, const RationalPoint& b) { return a.x == b.x && a.y == b.y; }),
          p.end());
  if (p.size() < 3) return {};
  std::vector<RationalPoint> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && orientation(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && orientation(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

std::vector<RationalPoint> on_ellipse(const std::vector<double>& angles, double a, double b, double cx, double cy) {
  std::vector<RationalPoint> out;
  for (double t : angles) out.push_back({Rational(cx + a * std::cos(t)), Rational(cy + b * std::sin(t))});
  return out;
}

bool valid_polygon(const std::vector<RationalPoint>& v) {
  try {
    Polygon p(v);
    return true;
  } catch (const InputError&) {
    return false;
  }
}

// n sorted angles in [0, 2π), each jittered within its own n-th of the circle.
std::vector<double> angles(int n) {
  std::vector<double> u;
  for (int k = 0; k < n; ++k) u.push_back(uniform(0, 1000000) / 1000000.0);
  std::sort(u.begin(), u.end());
  std::vector<double> out;
  for (int k = 0; k < n; ++k) out.push_back(2 * std::numbers::pi * (k + 0.3 + 0.4 * u[k]) / n);
  return out;
}

std::vector<RationalPoint> polygon_of_kind(const std::string& kind) {
  const double scale = std::pow(10.0, uniform(-6, 7));
  const double cx = scale * uniform(-5, 6), cy = scale * uniform(-5, 6);
  if (kind == "grid") {
    const int g = uniform(2, 21);
    const int n = uniform(3, 17);
    std::vector<RationalPoint> pts;
    for (int k = 0; k < n; ++k) pts.push_back({Rational(uniform(-g, g + 1)), Rational(uniform(-g, g + 1))});
    return hull(pts);
  }
  if (kind == "symmetric") {
    // Points p and −p about the centre: opposite edges exactly parallel.
    const int m = uniform(2, 9);
    const double a = scale, b = scale * uniform(1, 8) / 2.0;
    std::vector<double> t = angles(2 * m);
    std::vector<RationalPoint> half, out;
    for (int k = 0; k < m; ++k) half.push_back({Rational(a * std::cos(t[k])), Rational(b * std::sin(t[k]))});
    for (const auto& p : half) out.push_back({cx + p.x, cy + p.y});
    for (const auto& p : half) out.push_back({cx - p.x, cy - p.y});
    return out;
  }
  const int n = uniform(3, 17);
  std::vector<double> t = angles(n);
  double a = scale, b = scale;
  if (kind == "thin") b = scale / uniform(5, 60);
  if (kind == "ellipse") b = scale * uniform(5, 20) / 10.0;
  if (kind == "near-collinear" || kind == "short-edge") {
    // A vertex squeezed next to another: nearly collinear neighbours on a large circle, or a
    // very short edge.
    const int k = uniform(0, n);
    const double gap = kind == "short-edge" ? 1e-6 : 1e-3;
    t.insert(t.begin() + k + 1, t[k] + gap * (2 * std::numbers::pi / n));
  }
  return on_ellipse(t, a, b, cx, cy);
}

FingerRadius radius_for(const std::vector<RationalPoint>& v) {
  // A quarter of the cases have large fingers (d/3 to d/10), which stay close to each other.
  if (uniform(0, 4) == 0) return FingerRadius::relative(Rational(uniform(3, 11)));
  if (uniform(0, 2) == 0) return FingerRadius::relative(Rational(uniform(10, 201)));
  const double d = Polygon(v).diameter();
  return FingerRadius::absolute(Rational(d / uniform(10, 201)));
}

}  // namespace

void showValue(const ProblemCase& c, std::ostream& os) {
  os << c.kind << " polygon " << vertices_to_json(c.vertices).dump() << ", radius "
     << (c.radius.is_relative() ? "d/" : "") << to_string(c.radius.value());
}

rc::Gen<ProblemCase> problems() {
  return rc::gen::exec([] {
    static const char* const kinds[] = {"grid", "ellipse", "thin", "symmetric", "near-collinear", "short-edge"};
    return *problems(kinds[uniform(0, 6)]);
  });
}

rc::Gen<ProblemCase> problems(const std::string& kind) {
  return rc::gen::exec([kind] {
    ProblemCase c;
    c.kind = kind;
    for (int attempt = 0; attempt < 20; ++attempt) {
      c.vertices = polygon_of_kind(c.kind);
      if (c.vertices.size() < 3 || !valid_polygon(c.vertices)) continue;
      c.radius = radius_for(c.vertices);
      try {
        (void)c.problem();
        return c;
      } catch (const InputError&) {}
    }
    // A fallback that is always valid: the unit square, r = d/25.
    c = ProblemCase{{{Rational(0), Rational(0)},
                     {Rational(1), Rational(0)},
                     {Rational(1), Rational(1)},
                     {Rational(0), Rational(1)}},
                    FingerRadius::relative(Rational(25)),
                    "square"};
    return c;
  });
}

rc::Gen<Grasp> grasps() {
  return rc::gen::exec([] {
    std::array<double, 4> s;
    for (double& x : s) x = static_cast<double>(uniform<std::int64_t>(0, std::int64_t(1) << 53)) * 0x1p-53;
    std::sort(s.begin(), s.end());
    return Grasp{FingerParameter::make(s[0], "s"), FingerParameter::make(s[1], "s"), FingerParameter::make(s[2], "s"),
                 FingerParameter::make(s[3], "s")};
  });
}

Grasp valid_grasp(const Checker& checker, int tries) {
  for (int k = 0; k < tries; ++k) {
    Grasp g = *grasps();
    if (checker.check_grasp(g).verdict == Verdict::valid) return g;
  }
  RC_DISCARD("no valid grasp found");
}

Grasp partner_grasp(const Checker& checker, const Grasp& a) {
  if (*rc::gen::arbitrary<bool>()) {
    Grasp near;
    for (int i = 0; i < 4; ++i) {
      const double s = std::fmod(a[i].parameter().value + 1.0 + static_cast<double>(uniform(-300, 301)) * 1e-4, 1.0);
      near[i] = FingerParameter::make(s >= 1.0 ? 0.0 : s, "s");
    }
    if (checker.check_grasp(near).verdict == Verdict::valid) return near;
  }
  return valid_grasp(checker);
}

}  // namespace test
}  // namespace regrasp
