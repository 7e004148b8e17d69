// the headless modes' camera: a standard view, fitted to the trace, or following an element
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "bondsim/render/camera_view.h"
#include "bondsim/render/follow_camera.h"
#include "command_line.h"
#include "follow_target.h"

class vtkRenderer;

namespace bondsim::viewer {

class LiveScene;

/// Points a renderer's camera as `--camera` says: iso, top or front (fitted once, zoomed by
/// --zoom), fit (the probe trace so far, else the scene) or follow:PATH (FollowCamera at
/// --follow-distance and --follow-elevation, one damped step per frame).
class CameraRig {
 public:
  /// resolves a follow PATH against `scene`; throws std::runtime_error naming a bad one (see
  /// findFollowTarget), prefixed "--camera follow:PATH: "
  CameraRig(const CommandLine& options, const LiveScene& scene);
  /// the first picture: the view fitted, or the follow camera jumped to its target
  void start(vtkRenderer* renderer, const LiveScene& scene);
  /// one frame: fit refits to `trace` (world points, m), follow takes one damped step
  void frame(vtkRenderer* renderer, const LiveScene& scene,
             const std::vector<std::array<double, 3>>& trace);
  /// the follow target; nullopt unless --camera follow:PATH
  const std::optional<FollowTarget>& target() const { return target_; }

 private:
  std::optional<render::CameraView> view_;
  bool fit_ = false;
  double zoom_ = 1.0;
  std::optional<FollowTarget> target_;
  render::FollowCamera follow_;
};

}  // namespace bondsim::viewer
