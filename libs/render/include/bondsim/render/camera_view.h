#pragma once

#include <array>
#include <optional>
#include <string_view>
#include <vector>

class vtkRenderer;

namespace bondsim::render {

/// Standard viewpoints; the world's z axis points up and the floor is the XY plane.
enum class CameraView {
  Iso,    ///< from +x, -y, +z, looking at the scene's centre
  Top,    ///< from +z straight down, x to the right
  Front,  ///< from -y, z up
};

/// Parses "iso", "top" or "front"; nullopt otherwise.
std::optional<CameraView> parseCameraView(std::string_view text);

/// Points the renderer's camera at all visible actors from the given viewpoint.
void applyCameraView(vtkRenderer* renderer, CameraView view);

/// `--camera fit`: the iso viewpoint fitted to `points` (world, m; e.g. a probe trace) with a
/// margin, at least `minExtent` m across; with fewer than two points, to all visible actors (the
/// arena) as applyCameraView(Iso) does.
void fitCamera(vtkRenderer* renderer, const std::vector<std::array<double, 3>>& points,
               double minExtent = 0.5);

}  // namespace bondsim::render
