// Pictures of the model as SVG: polygon, offset boundary, origin, grasps and finger tracks.
#pragma once

#include <optional>
#include <string>

#include "regrasp/grasp.hpp"
#include "regrasp/problem.hpp"
#include "regrasp/regrasp_motion.hpp"

namespace regrasp {

/// What to draw over the polygon and its offset boundary.
struct DrawingRequest {
  std::optional<Grasp> grasp;          ///< finger discs with inward normals
  std::optional<RegraspMotion> motion; ///< finger tracks from the motion's start to its end
  std::string title;
};

/// A self-contained SVG document (y axis up, as in the model).
std::string svg_drawing(const Problem& problem, const DrawingRequest& request);

}  // namespace regrasp
