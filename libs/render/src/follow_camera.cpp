#include "bondsim/render/follow_camera.h"

#include <vtkCamera.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace bondsim::render {

FollowCamera::FollowCamera(const FollowSettings& settings) {
  setSettings(settings);
}

void FollowCamera::setSettings(const FollowSettings& settings) {
  settings_ = settings;
  settings_.distance = settings.distance > 0.0 ? settings.distance : 1.0;
  settings_.elevation = std::clamp(settings.elevation, -89.0, 89.0);
  settings_.smoothing = settings.smoothing > 0.0 ? std::min(settings.smoothing, 1.0) : 1.0;
}

void FollowCamera::reset(const std::array<double, 3>& target) {
  focal_ = target;
  started_ = true;
}

void FollowCamera::step(const std::array<double, 3>& target) {
  if (!started_) return reset(target);
  for (int i = 0; i < 3; ++i) focal_[i] += settings_.smoothing * (target[i] - focal_[i]);
}

std::array<double, 3> FollowCamera::position() const {
  const double el = settings_.elevation * std::numbers::pi / 180.0;
  const double az = settings_.azimuth * std::numbers::pi / 180.0;
  const double d = settings_.distance;
  return {focal_[0] + d * std::cos(el) * std::cos(az), focal_[1] + d * std::cos(el) * std::sin(az),
          focal_[2] + d * std::sin(el)};
}

void FollowCamera::apply(vtkCamera* camera) const {
  const auto p = position();
  camera->SetFocalPoint(focal_[0], focal_[1], focal_[2]);
  camera->SetPosition(p[0], p[1], p[2]);
  camera->SetViewUp(0.0, 0.0, 1.0);
}

}  // namespace bondsim::render
