#include "regrasp/io/svg_drawing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>

#include "regrasp/io/markup_text.hpp"

namespace regrasp {
namespace {

constexpr double kCanvas = 640;  // pixels, the larger side
constexpr double kMargin = 24;
constexpr int kTrackSamples = 240;
constexpr const char* kFingerColours[4] = {"#d62728", "#1f77b4", "#2ca02c", "#9467bd"};

// Maps model coordinates to SVG pixels, flipping y.
struct Frame {
  double min_x, max_y, scale;
  double x(double v) const { return kMargin + (v - min_x) * scale; }
  double y(double v) const { return kMargin + (max_y - v) * scale; }
};

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

// Key times of an animation need more digits than coordinates: they must keep increasing.
std::string fraction(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6f", v);
  return buf;
}

}  // namespace

namespace {

// What a locus piece is drawn from, for a notch's title.
std::string feature_name(const LocusPiece& p) {
  return (p.kind == LocusPiece::Kind::segment ? "edge " : "vertex ") + std::to_string(p.feature);
}

// Γ's notches as red dots, each titled with the two features a finger there touches.
void draw_notches(std::ostringstream& s, const Frame& f, const FingerLocus& locus) {
  for (std::size_t k = 0; k < locus.notches.size(); ++k) {
    const LocusPiece& after = locus.pieces[locus.notches[k]];
    const LocusPiece& before = locus.pieces[(locus.notches[k] + locus.pieces.size() - 1) % locus.pieces.size()];
    s << "<circle class=\"notch\" cx=\"" << num(f.x(after.start.x)) << "\" cy=\"" << num(f.y(after.start.y))
      << "\" r=\"4\" fill=\"#d62728\"><title>notch " << k << ": touches " << feature_name(before) << " and "
      << feature_name(after) << "</title></circle>\n";
  }
}

}  // namespace

namespace {

// Legend entries laid out in lines of at most `chars` characters, as <text> lines from `y` down.
double legend(std::ostringstream& s, const std::vector<std::string>& entries, double y, double width) {
  const std::size_t chars = static_cast<std::size_t>(std::max(40.0, (width - 2 * kMargin) / 6.2));
  std::vector<std::string> lines{""};
  for (const std::string& e : entries) {
    if (!lines.back().empty() && lines.back().size() + 3 + e.size() > chars) lines.emplace_back();
    lines.back() += (lines.back().empty() ? "" : " · ") + e;
  }
  for (const std::string& line : lines) {
    s << "<text class=\"legend\" x=\"" << num(kMargin) << "\" y=\"" << num(y)
      << "\" font-family=\"sans-serif\" font-size=\"11\" fill=\"#333\">" << markup_escaped(line) << "</text>\n";
    y += 15;
  }
  return y;
}

std::vector<std::string> drawing_legend(const Problem& problem, const DrawingRequest& request) {
  std::vector<std::string> out{"grey: the polygon", "dashed grey: the offset boundary (finger centres)",
                               "black dot: its origin s = 0"};
  if (!problem.polygon.is_convex()) out.push_back("red dots: notches");
  if (request.grasp) out.push_back("fingers 0-3 (red, blue, green, purple), each line its inward normal");
  if (request.motion) out.push_back("tracks: each finger's travel; dashed discs: where they end");
  if (request.failing_cofactor >= 0 || (request.witness && request.witness->cofactor >= 0))
    out.push_back("ringed finger i: cofactor i (the wrenches of the other three) has the wrong sign");
  if (request.failing_pair[0] >= 0 || (request.witness && request.witness->fingers[0] >= 0))
    out.push_back("filled red: two fingers closer than 2r");
  if (request.witness) out.push_back("red outlines, numbered: the fingers at the witness's instant");
  if (request.weakest) out.push_back("orange dashed outlines: the fingers where the least grasp quality is reached");
  return out;
}

struct DrawingCanvas {
  Frame f;
  double width, height;
};

DrawingCanvas drawing_canvas(const Problem& problem) {
  const double r = problem.radius;
  double min_x = 1e300, max_x = -1e300, min_y = 1e300, max_y = -1e300;
  for (const Vec2& v : problem.polygon.vertices()) {
    min_x = std::min(min_x, v.x - r), max_x = std::max(max_x, v.x + r);
    min_y = std::min(min_y, v.y - r), max_y = std::max(max_y, v.y + r);
  }
  // Finger discs reach 2r beyond the polygon.
  min_x -= r, max_x += r, min_y -= r, max_y += r;
  const double scale = kCanvas / std::max(max_x - min_x, max_y - min_y);
  return {{min_x, max_y, scale}, (max_x - min_x) * scale + 2 * kMargin, (max_y - min_y) * scale + 2 * kMargin};
}

// The polygon, its offset boundary (segments as lines, arcs as SVG arcs: counter-clockwise in
// the model is clockwise on the flipped page, sweep flag 1; every exterior angle is below π:
// small arc), the origin and the notches.
void draw_polygon_and_boundary(std::ostringstream& s, const Frame& f, const Problem& problem) {
  const auto& b = problem.boundary;
  const double r = problem.radius;
  s << "<polygon fill=\"#e8e8e8\" stroke=\"black\" stroke-width=\"1.5\" points=\"";
  for (const Vec2& v : problem.polygon.vertices()) s << num(f.x(v.x)) << ',' << num(f.y(v.y)) << ' ';
  s << "\"/>\n";
  const FingerState origin = b.state(0.0);
  s << "<path fill=\"none\" stroke=\"#888\" stroke-dasharray=\"4 3\" d=\"M " << num(f.x(origin.centre.x)) << ' '
    << num(f.y(origin.centre.y));
  for (std::size_t m = 0; m < b.features().size(); ++m) {
    const auto& feat = b.features()[m];
    const FingerState end = b.state_on_feature(m, feat.length);
    if (feat.kind == BoundaryFeature::Kind::segment)
      s << " L " << num(f.x(end.centre.x)) << ' ' << num(f.y(end.centre.y));
    else
      s << " A " << num(r * f.scale) << ' ' << num(r * f.scale) << " 0 0 1 " << num(f.x(end.centre.x)) << ' '
        << num(f.y(end.centre.y));
  }
  s << " Z\"/>\n";
  s << "<circle cx=\"" << num(f.x(origin.centre.x)) << "\" cy=\"" << num(f.y(origin.centre.y))
    << "\" r=\"4\" fill=\"black\"><title>origin (s = 0)</title></circle>\n";
  s << "<text x=\"" << num(f.x(origin.centre.x) + 6) << "\" y=\"" << num(f.y(origin.centre.y) + 14)
    << "\" font-family=\"sans-serif\" font-size=\"11\">s=0</text>\n";
  if (!problem.polygon.is_convex()) draw_notches(s, f, b.locus());
}

// A finger's disc at parameter p, its number beside it (outside, away from the polygon) and,
// unless hollow (a target), its inward normal at each contact.
void draw_finger(std::ostringstream& s, const Frame& f, const Problem& problem, const FingerPosition& p, int i,
                 bool hollow) {
  const double r = problem.radius;
  const double at = approximate_parameter(problem.boundary, p);
  const FingerState st = problem.boundary.state(at);
  s << "<circle cx=\"" << num(f.x(st.centre.x)) << "\" cy=\"" << num(f.y(st.centre.y)) << "\" r=\"" << num(r * f.scale)
    << "\" fill=\"" << (hollow ? "none" : kFingerColours[i]) << "\" fill-opacity=\"0.35\" stroke=\""
    << kFingerColours[i] << "\"" << (hollow ? " stroke-dasharray=\"3 2\"" : "") << "><title>finger " << i << " s=" << at
    << "</title></circle>\n";
  if (hollow) return;
  const Vec2 label = st.centre - (r + 9 / f.scale) * st.normal;
  s << "<text class=\"finger-number\" x=\"" << num(f.x(label.x)) << "\" y=\"" << num(f.y(label.y) + 4)
    << "\" text-anchor=\"middle\" font-family=\"sans-serif\" font-size=\"12\" font-weight=\"bold\" fill=\""
    << kFingerColours[i] << "\">" << i << "</text>\n";
  for (const LocusContact& c : finger_contacts(problem, p)) {
    const Vec2 tip = c.point + (2.5 * r) * c.normal;
    s << "<line x1=\"" << num(f.x(c.point.x)) << "\" y1=\"" << num(f.y(c.point.y)) << "\" x2=\"" << num(f.x(tip.x))
      << "\" y2=\"" << num(f.y(tip.y)) << "\" stroke=\"" << kFingerColours[i] << "\" stroke-width=\"2\"/>\n";
  }
}

void draw_tracks(std::ostringstream& s, const Frame& f, const Problem& problem, const RegraspMotion& m) {
  for (int i = 0; i < 4; ++i) {
    s << "<polyline fill=\"none\" stroke=\"" << kFingerColours[i] << "\" stroke-width=\"2.5\" points=\"";
    for (int k = 0; k <= kTrackSamples; ++k) {
      const FingerState st = problem.boundary.state(m.fingers[i].at(static_cast<double>(k) / kTrackSamples));
      s << num(f.x(st.centre.x)) << ',' << num(f.y(st.centre.y)) << ' ';
    }
    s << "\"/>\n";
    draw_finger(s, f, problem, m.fingers[i].end, i, true);
  }
}

// The failing condition over a state: the cofactor's finger ringed, a close pair filled red.
void draw_failure(std::ostringstream& s, const Frame& f, const Problem& problem, const Grasp& state, int cofactor,
                  const std::array<int, 2>& pair, const std::string& label) {
  const double r = problem.radius;
  for (int i = 0; i < 4; ++i) {
    const FingerState st = problem.boundary.state(approximate_parameter(problem.boundary, state[i]));
    if (i == pair[0] || i == pair[1])
      s << "<circle class=\"failing\" cx=\"" << num(f.x(st.centre.x)) << "\" cy=\"" << num(f.y(st.centre.y))
        << "\" r=\"" << num(r * f.scale) << "\" fill=\"#c00\" fill-opacity=\"0.5\" stroke=\"#c00\"><title>finger " << i
        << ": " << markup_escaped(label) << "</title></circle>\n";
    if (i == cofactor)
      s << "<circle class=\"failing\" cx=\"" << num(f.x(st.centre.x)) << "\" cy=\"" << num(f.y(st.centre.y))
        << "\" r=\"" << num(1.7 * r * f.scale + 3) << "\" fill=\"none\" stroke=\"#c00\" stroke-width=\"2\""
        << " stroke-dasharray=\"5 3\"><title>cofactor " << i
        << " (the wrenches of the other fingers): " << markup_escaped(label) << "</title></circle>\n";
  }
}

// The fingers where the witness says the regrasp fails, outlined red with their normals.
void draw_witness(std::ostringstream& s, const Frame& f, const Problem& problem, const DrawingRequest::Witness& w) {
  const double r = problem.radius;
  for (int i = 0; i < 4; ++i) {
    const FingerState st = problem.boundary.state(approximate_parameter(problem.boundary, w.state[i]));
    s << "<circle cx=\"" << num(f.x(st.centre.x)) << "\" cy=\"" << num(f.y(st.centre.y)) << "\" r=\""
      << num(r * f.scale) << "\" fill=\"none\" stroke=\"#c00\" stroke-width=\"2\"><title>finger " << i
      << " at the witness: " << markup_escaped(w.label) << "</title></circle>\n";
    const Vec2 tip = st.contact + (2.5 * r) * st.normal;
    s << "<line x1=\"" << num(f.x(st.contact.x)) << "\" y1=\"" << num(f.y(st.contact.y)) << "\" x2=\""
      << num(f.x(tip.x)) << "\" y2=\"" << num(f.y(tip.y))
      << "\" stroke=\"#c00\" stroke-width=\"1.5\" stroke-dasharray=\"2 2\"/>\n";
    const Vec2 label = st.centre - (r + 9 / f.scale) * st.normal;
    s << "<text class=\"finger-number\" x=\"" << num(f.x(label.x)) << "\" y=\"" << num(f.y(label.y) + 4)
      << "\" text-anchor=\"middle\" font-family=\"sans-serif\" font-size=\"12\" fill=\"#c00\">" << i << "</text>\n";
  }
  draw_failure(s, f, problem, w.state, w.cofactor, w.fingers, w.label);
}

// The fingers of a regrasp's weakest state (its least ε), dashed orange and numbered.
void draw_weakest(std::ostringstream& s, const Frame& f, const Problem& problem, const Grasp& state,
                  const std::string& label) {
  const double r = problem.radius;
  for (int i = 0; i < 4; ++i) {
    const FingerState st = problem.boundary.state(approximate_parameter(problem.boundary, state[i]));
    s << "<circle class=\"weakest\" cx=\"" << num(f.x(st.centre.x)) << "\" cy=\"" << num(f.y(st.centre.y)) << "\" r=\""
      << num(r * f.scale) << "\" fill=\"none\" stroke=\"#e07000\" stroke-width=\"2\""
      << " stroke-dasharray=\"4 2\"><title>finger " << i << ": " << markup_escaped(label) << "</title></circle>\n";
    const Vec2 at = st.centre + (r + 9 / f.scale) * st.normal;
    s << "<text class=\"finger-number\" x=\"" << num(f.x(at.x)) << "\" y=\"" << num(f.y(at.y) + 4)
      << "\" text-anchor=\"middle\" font-family=\"sans-serif\" font-size=\"11\" fill=\"#e07000\">" << i << "</text>\n";
  }
}

}  // namespace

std::string svg_drawing(const Problem& problem, const DrawingRequest& request) {
  const DrawingCanvas c = drawing_canvas(problem);
  const Frame& f = c.f;
  std::ostringstream body;
  draw_polygon_and_boundary(body, f, problem);
  if (request.motion) draw_tracks(body, f, problem, *request.motion);
  if (request.grasp) {
    for (int i = 0; i < 4; ++i) draw_finger(body, f, problem, (*request.grasp)[i], i, false);
    if (!request.witness)
      draw_failure(body, f, problem, *request.grasp, request.failing_cofactor, request.failing_pair, request.verdict);
  }
  if (request.witness) draw_witness(body, f, problem, *request.witness);
  if (request.weakest) draw_weakest(body, f, problem, *request.weakest, request.quality);
  // Under the picture: the title, the verdict (red for a witness) and the legend.
  std::ostringstream foot;
  double y = c.height + 12;
  if (!request.title.empty())
    foot << "<text x=\"" << num(kMargin) << "\" y=\"" << num(y) << "\" font-family=\"sans-serif\" font-size=\"13\">"
         << markup_escaped(request.title) << "</text>\n";
  if (!request.verdict.empty())
    foot << "<text class=\"verdict\" x=\"" << num(kMargin) << "\" y=\"" << num(y += 18)
         << "\" font-family=\"sans-serif\" font-size=\"13\"" << (request.witness ? " fill=\"#c00\"" : "") << ">"
         << markup_escaped(request.verdict) << "</text>\n";
  if (!request.quality.empty())
    foot << "<text class=\"quality\" x=\"" << num(kMargin) << "\" y=\"" << num(y += 18)
         << "\" font-family=\"sans-serif\" font-size=\"13\">" << markup_escaped(request.quality) << "</text>\n";
  y = legend(foot, drawing_legend(problem, request), y + 18, c.width);
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(c.width) << "\" height=\"" << num(y)
    << "\" viewBox=\"0 0 " << num(c.width) << ' ' << num(y)
    << "\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    << body.str() << foot.str() << "</svg>\n";
  return s.str();
}

std::string svg_locus(const std::vector<Vec2>& vertices, double r, const FingerLocus& locus, const std::string& title) {
  double min_x = 1e300, max_x = -1e300, min_y = 1e300, max_y = -1e300;
  for (const Vec2& v : vertices) {
    min_x = std::min(min_x, v.x - r), max_x = std::max(max_x, v.x + r);
    min_y = std::min(min_y, v.y - r), max_y = std::max(max_y, v.y + r);
  }
  const double scale = kCanvas / std::max(max_x - min_x, max_y - min_y);
  const Frame f{min_x, max_y, scale};
  const double width = (max_x - min_x) * scale + 2 * kMargin, height = (max_y - min_y) * scale + 2 * kMargin;
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(width) << "\" height=\"" << num(height + 56)
    << "\" viewBox=\"0 0 " << num(width) << ' ' << num(height + 56) << "\">\n";
  s << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s << "<polygon fill=\"#e8e8e8\" stroke=\"black\" stroke-width=\"1.5\" points=\"";
  for (const Vec2& v : vertices) s << num(f.x(v.x)) << ',' << num(f.y(v.y)) << ' ';
  s << "\"/>\n";
  if (!locus.pieces.empty()) {
    // Γ as one path: lines along offset segments, arcs about convex vertices (counter-clockwise
    // in the model, so clockwise on the flipped page: sweep flag 1).
    const Vec2 o = locus.pieces.front().start;
    s << "<path class=\"locus\" fill=\"none\" stroke=\"#1f77b4\" stroke-width=\"2\" d=\"M " << num(f.x(o.x)) << ' '
      << num(f.y(o.y));
    for (const LocusPiece& p : locus.pieces) {
      if (p.kind == LocusPiece::Kind::segment)
        s << " L ";
      else
        s << " A " << num(r * scale) << ' ' << num(r * scale) << " 0 " << (p.to - p.from > std::numbers::pi ? 1 : 0)
          << " 1 ";
      s << num(f.x(p.end.x)) << ' ' << num(f.y(p.end.y));
    }
    s << " Z\"><title>the finger locus: length " << num(locus.length) << ", " << locus.pieces.size()
      << " pieces</title></path>\n";
    s << "<circle cx=\"" << num(f.x(o.x)) << "\" cy=\"" << num(f.y(o.y)) << "\" r=\"3\" fill=\"#1f77b4\"/>\n"
      << "<text x=\"" << num(f.x(o.x) + 5) << "\" y=\"" << num(f.y(o.y) + 14)
      << "\" font-family=\"sans-serif\" font-size=\"11\">s=0</text>\n";
  }
  draw_notches(s, f, locus);
  const double y = height + 16;
  s << "<text x=\"" << num(kMargin) << "\" y=\"" << num(y) << "\" font-family=\"sans-serif\" font-size=\"13\">"
    << markup_escaped(title) << "</text>\n";
  s << "<text x=\"" << num(kMargin) << "\" y=\"" << num(y + 18)
    << "\" font-family=\"sans-serif\" font-size=\"11\">grey: the polygon; blue: the finger locus (where a finger's "
       "centre can be, r = "
    << num(r) << "); red: its " << locus.notches.size() << (locus.notches.size() == 1 ? " notch" : " notches")
    << " (a finger there touches two features)</text>\n";
  s << "</svg>\n";
  return s.str();
}

namespace {

std::vector<std::string> scene_legend(const std::vector<SceneBody>& bodies, const SceneOverlay& overlay,
                                      const SceneAnimation& animation) {
  std::vector<std::string> out{"grey: obstacles", "blue: the body (red where it collides)",
                               "fingers 0-3: red, blue, green, purple"};
  if (!overlay.edges.empty()) out.push_back("thin grey: roadmap edges");
  if (!overlay.nodes.empty()) out.push_back("dots: roadmap nodes");
  if (!overlay.path.empty()) out.push_back("orange: the path");
  if (std::any_of(bodies.begin(), bodies.end(), [](const SceneBody& b) { return !b.tag.empty(); }))
    out.push_back("start and goal as labelled");
  if (!animation.frames.empty()) out.push_back("the body moves along the path, the clock under it");
  return out;
}

}  // namespace

std::string svg_scene(const Problem& problem, const Environment& environment, const std::vector<SceneBody>& bodies,
                      const std::string& title, const SceneOverlay& overlay, const SceneAnimation& animation) {
  const auto b = environment.bounds_double();
  const double scale = kCanvas / std::max(b[2] - b[0], b[3] - b[1]);
  const Frame f{b[0], b[3], scale};
  const double width = (b[2] - b[0]) * scale + 2 * kMargin, height = (b[3] - b[1]) * scale + 2 * kMargin;
  std::ostringstream foot;
  if (!title.empty())
    foot << "<text x=\"" << num(kMargin) << "\" y=\"" << num(height + 12)
         << "\" font-family=\"sans-serif\" font-size=\"13\">" << markup_escaped(title) << "</text>\n";
  const double clock_y = legend(foot, scene_legend(bodies, overlay, animation), height + 28, width);
  const double total = clock_y + (animation.frames.empty() ? 0 : 16);
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(width) << "\" height=\"" << num(total)
    << "\" viewBox=\"0 0 " << num(width) << ' ' << num(total) << "\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    << "<rect x=\"" << num(f.x(b[0])) << "\" y=\"" << num(f.y(b[3])) << "\" width=\"" << num((b[2] - b[0]) * scale)
    << "\" height=\"" << num((b[3] - b[1]) * scale) << "\" fill=\"none\" stroke=\"black\" stroke-width=\"2\"/>\n"
    << foot.str();
  auto polygon = [&](const std::vector<Vec2>& points, const char* fill, const std::string& tip) {
    s << "<polygon fill=\"" << fill << "\" stroke=\"black\" stroke-width=\"1\" points=\"";
    for (const Vec2& v : points) s << num(f.x(v.x)) << ',' << num(f.y(v.y)) << ' ';
    s << "\">" << (tip.empty() ? "" : "<title>" + markup_escaped(tip) + "</title>") << "</polygon>\n";
  };
  for (std::size_t k = 0; k < environment.obstacles().size(); ++k)
    polygon(environment.obstacles()[k].vertices(), "#9a9a9a", "obstacle " + std::to_string(k));
  for (const auto& e : overlay.edges)
    s << "<line x1=\"" << num(f.x(e[0].x)) << "\" y1=\"" << num(f.y(e[0].y)) << "\" x2=\"" << num(f.x(e[1].x))
      << "\" y2=\"" << num(f.y(e[1].y)) << "\" stroke=\"#bbbbbb\" stroke-width=\"0.8\"/>\n";
  for (const Vec2& v : overlay.nodes)
    s << "<circle cx=\"" << num(f.x(v.x)) << "\" cy=\"" << num(f.y(v.y)) << "\" r=\"2\" fill=\"#555\"/>\n";
  if (!overlay.path.empty()) {
    s << "<polyline fill=\"none\" stroke=\"#e6550d\" stroke-width=\"3\" points=\"";
    for (const Vec2& v : overlay.path) s << num(f.x(v.x)) << ',' << num(f.y(v.y)) << ' ';
    s << "\"/>\n";
  }
  auto body = [&](const SceneBody& shown) {
    const PlacedBody placed = place_body(problem, shown.fingers, shown.placement);
    polygon(placed.polygon, shown.colliding ? "#fcae91" : "#c6dbef", shown.label);
    for (int i = 0; i < 4; ++i) {
      const char* colour = kFingerColours[shown.colours[static_cast<std::size_t>(i)] & 3];
      s << "<circle cx=\"" << num(f.x(placed.centres[i].x)) << "\" cy=\"" << num(f.y(placed.centres[i].y)) << "\" r=\""
        << num(problem.radius * scale) << "\" fill=\"" << colour << "\" fill-opacity=\"0.6\" stroke=\"" << colour
        << "\"><title>finger " << i << "</title></circle>\n";
    }
  };
  for (const SceneBody& shown : bodies) body(shown);
  // The tags over every body (a later one may cover the start).
  for (const SceneBody& shown : bodies)
    if (!shown.tag.empty())
      s << "<text class=\"tag\" x=\"" << num(f.x(shown.placement.x)) << "\" y=\"" << num(f.y(shown.placement.y) + 4)
        << "\" text-anchor=\"middle\" font-family=\"sans-serif\" font-size=\"12\" font-weight=\"bold\" "
           "stroke=\"white\" stroke-width=\"3\" paint-order=\"stroke\">"
        << markup_escaped(shown.tag) << "</text>\n";
  // Frame k of n shows during [k/n, (k+1)/n) of each cycle (discrete SMIL animation of display).
  const std::size_t n = animation.frames.size();
  const std::string cycle = num(static_cast<double>(n) * animation.seconds_per_frame) + "s";
  for (std::size_t k = 0; k < n; ++k) {
    const std::string on = fraction(static_cast<double>(k) / static_cast<double>(n));
    const std::string off = fraction(static_cast<double>(k + 1) / static_cast<double>(n));
    const std::string times = k == 0 ? (n == 1 ? "0" : "0;" + off) : k + 1 == n ? "0;" + on : "0;" + on + ";" + off;
    const std::string values = k == 0       ? (n == 1 ? "inline" : "inline;none")
                               : k + 1 == n ? "none;inline"
                                            : "none;inline;none";
    s << "<g display=\"" << (k == 0 ? "inline" : "none")
      << "\"><animate attributeName=\"display\" calcMode=\"discrete\" dur=\"" << cycle
      << "\" repeatCount=\"indefinite\" keyTimes=\"" << times << "\" values=\"" << values << "\"/>\n";
    body(animation.frames[k]);
    char clock[64];
    std::snprintf(clock, sizeof clock, "%.2f s of %.2f s", static_cast<double>(k) * animation.seconds_per_frame,
                  static_cast<double>(n) * animation.seconds_per_frame);
    s << "<text class=\"clock\" x=\"" << num(kMargin) << "\" y=\"" << num(clock_y)
      << "\" font-family=\"sans-serif\" font-size=\"12\">" << markup_escaped(animation.frames[k].label)
      << (animation.frames[k].label.empty() ? "" : " · ") << clock << "</text>\n";
    s << "</g>\n";
  }
  s << "</svg>\n";
  return s.str();
}

}  // namespace regrasp
