// Pictures of the model as SVG: polygon, offset boundary, origin, grasps and finger tracks.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "regrasp/model/environment.hpp"
#include "regrasp/model/finger_locus.hpp"
#include "regrasp/model/grasp.hpp"
#include "regrasp/model/placement.hpp"
#include "regrasp/model/problem.hpp"
#include "regrasp/model/regrasp_motion.hpp"

namespace regrasp {

/// What to draw over the polygon and its offset boundary.
struct DrawingRequest {
  std::optional<Grasp> grasp;           ///< finger discs with inward normals
  std::optional<RegraspMotion> motion;  ///< finger tracks from the motion's start to its end (between parameters)
  std::string title;
  /// A second line under the title: what a backend says of the grasp or regrasp.
  std::string verdict;
  /// The failing condition of an invalid grasp: the finger whose cofactor (the wrenches of the
  /// other three) has the wrong sign, ringed, or the pair too close, filled red.
  int failing_cofactor = -1;
  std::array<int, 2> failing_pair{-1, -1};
  /// An invalid regrasp's witness: the fingers at its instant, outlined in red (the failing
  /// pair's discs filled, or the failing cofactor's finger ringed), labelled.
  struct Witness {
    Grasp state;
    std::array<int, 2> fingers{-1, -1};  ///< a pair too close, if that is the failure
    int cofactor = -1;                   ///< the failing cofactor, if form closure fails
    std::string label;
  };
  std::optional<Witness> witness;
  /// The certified grasp quality (docs/model.md §15), a line of its own under the verdict.
  std::string quality;
  /// A regrasp's weakest state, where its least ε is reached: drawn dashed orange, numbered.
  std::optional<Grasp> weakest;
};

/// A self-contained SVG document (y axis up, as in the model): each finger numbered, a legend of
/// what is drawn, the title and the verdict under it.
std::string svg_drawing(const Problem& problem, const DrawingRequest& request);

/// A simple polygon (filled) and its finger locus Γ (finger_locus.hpp): the curve, its origin
/// (s = 0) and its notches (red, each titled with the features it touches), with a legend; y up.
std::string svg_locus(const std::vector<Vec2>& vertices, double r, const FingerLocus& locus, const std::string& title);

/// One body to draw in a scene: the polygon and its finger discs at a placement.
struct SceneBody {
  Placement placement;
  std::array<double, 4> fingers{};
  bool colliding = false;                  ///< drawn in red
  std::string label;                       ///< a tooltip
  std::array<int, 4> colours{0, 1, 2, 3};  ///< finger i is drawn in finger colour colours[i]
  std::string tag;                         ///< written beside the body ("start", "goal")
};

/// Lines over a scene: a roadmap's edges (thin), its nodes (dots), a path (thick).
struct SceneOverlay {
  std::vector<std::array<Vec2, 2>> edges;
  std::vector<Vec2> nodes;
  std::vector<Vec2> path;
};

/// Bodies shown one after another, over and over (SVG animation, no script).
struct SceneAnimation {
  std::vector<SceneBody> frames;
  double seconds_per_frame = 0.04;
};

/// The workspace (rectangle, obstacles) with bodies in it, as a self-contained SVG (y up), a
/// legend of what is drawn under the title; with an animation, its frames play over the still
/// picture, each with its label and a clock (seconds into the cycle).
std::string svg_scene(const Problem& problem, const Environment& environment, const std::vector<SceneBody>& bodies,
                      const std::string& title, const SceneOverlay& overlay = {}, const SceneAnimation& animation = {});

}  // namespace regrasp
