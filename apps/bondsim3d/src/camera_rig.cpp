#include "camera_rig.h"

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <stdexcept>

#include "live_scene.h"

namespace bondsim::viewer {

CameraRig::CameraRig(const CommandLine& options, const LiveScene& scene)
    : view_(render::parseCameraView(options.camera)),
      fit_(options.camera == "fit"),
      zoom_(options.zoom) {
  const std::string prefix = "follow:";
  if (options.camera.rfind(prefix, 0) == 0) {
    const std::string path = options.camera.substr(prefix.size());
    try {
      target_ = findFollowTarget(scene, path);
    } catch (const std::runtime_error& e) {
      throw std::runtime_error("--camera " + options.camera + ": " + e.what());
    }
    render::FollowSettings settings;
    settings.distance = options.followDistance;
    settings.elevation = options.followElevation;
    follow_.setSettings(settings);
  }
}

void CameraRig::start(vtkRenderer* renderer, const LiveScene& scene) {
  if (target_) {
    follow_.reset(followPoint(scene, *target_));
    follow_.apply(renderer->GetActiveCamera());
  } else if (fit_) {
    render::fitCamera(renderer, {});
    renderer->GetActiveCamera()->Zoom(zoom_);
  } else {
    render::applyCameraView(renderer, view_.value_or(render::CameraView::Iso));
    renderer->GetActiveCamera()->Zoom(zoom_);
  }
  renderer->ResetCameraClippingRange();
}

void CameraRig::frame(vtkRenderer* renderer, const LiveScene& scene,
                      const std::vector<std::array<double, 3>>& trace) {
  if (target_) {
    follow_.step(followPoint(scene, *target_));
    follow_.apply(renderer->GetActiveCamera());
  } else if (fit_) {
    render::fitCamera(renderer, trace);
    renderer->GetActiveCamera()->Zoom(zoom_);
  }
  renderer->ResetCameraClippingRange();
}

}  // namespace bondsim::viewer
