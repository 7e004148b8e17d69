#include "bondsim/render/scene_recorder.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

#include "bondsim/render/offscreen_renderer.h"
#include "bondsim/render/scene_actors.h"
#include "bondsim/render/video_overlay.h"
#include "bondsim/scene/kinematics.h"
#include "bondsim/scene/scene_instance.h"

namespace bondsim::render {

struct SceneRecorder::Impl {
  OffscreenRenderer off;
  SceneActors actors;
  Impl(const scene::SceneInstance& scene, const scene::Kinematics& kinematics, int width,
       int height)
      : off(width, height), actors(scene, kinematics) {}
};

int timeStampScale(int height) {
  return std::max(2, height / 240);
}

SceneRecorder::SceneRecorder(const scene::SceneInstance& scene, const scene::Kinematics& kinematics,
                             int width, int height, const RecordingOverlays& overlays)
    : impl_(std::make_unique<Impl>(scene, kinematics, width, height)),
      overlays_(overlays),
      trace_(overlays.trace) {
  const int probes = static_cast<int>(scene.probes.size());
  if (overlays_.traceProbe >= probes) {
    throw std::invalid_argument("SceneRecorder: probe " + std::to_string(overlays_.traceProbe) +
                                " cannot be traced, the scene has " + std::to_string(probes) +
                                " probes");
  }
  impl_->actors.addTo(impl_->off.renderer());
  trace_.addTo(impl_->off.renderer());
  trace_.setVisible(overlays_.traceProbe >= 0);
  bar_.setViewHeight(height);
  bar_.addTo(impl_->off.renderer());
  setColourScale(overlays_.colour);
}

void SceneRecorder::setColourScale(const std::optional<ColourScale>& scale) {
  overlays_.colour = scale;
  trace_.setColourScale(scale);
  if (scale) bar_.setScale(*scale);
  bar_.setVisible(scale.has_value() && overlays_.traceProbe >= 0);
}

SceneRecorder::~SceneRecorder() = default;

void SceneRecorder::setBackground(const std::array<double, 3>& rgb) {
  impl_->off.renderer()->SetBackground(rgb[0], rgb[1], rgb[2]);
}

void SceneRecorder::copyCamera(vtkCamera* camera) {
  vtkCamera* own = impl_->off.renderer()->GetActiveCamera();
  own->SetPosition(camera->GetPosition());
  own->SetFocalPoint(camera->GetFocalPoint());
  own->SetViewUp(camera->GetViewUp());
  own->SetViewAngle(camera->GetViewAngle());
  own->SetParallelProjection(camera->GetParallelProjection());
  own->SetParallelScale(camera->GetParallelScale());
  impl_->off.renderer()->ResetCameraClippingRange();
}

vtkRenderer* SceneRecorder::renderer() const {
  return impl_->off.renderer();
}

int SceneRecorder::width() const {
  return impl_->off.width();
}

int SceneRecorder::height() const {
  return impl_->off.height();
}

void SceneRecorder::pose(const scene::Kinematics& kinematics, std::optional<double> colour) {
  impl_->actors.updateTransforms(kinematics);
  if (overlays_.traceProbe >= 0) {
    const scene::Vec3 p = kinematics.probeWorld(static_cast<std::size_t>(overlays_.traceProbe));
    if (colour && overlays_.colour) {
      trace_.addPoint({p.x, p.y, p.z}, *colour);
      const auto [lo, hi] = trace_.colourRange();
      bar_.setRange(lo, hi);
    } else {
      trace_.addPoint({p.x, p.y, p.z});
    }
  }
}

namespace {

void stampTime(RgbImage& image, double time) {
  TextStyle style;
  style.scale = timeStampScale(image.height());
  drawTimeStamp(image, time, style);
}

}  // namespace

RgbImage SceneRecorder::render(double time) {
  impl_->off.renderer()->ResetCameraClippingRange();
  RgbImage image = impl_->off.render();
  if (overlays_.timeStamp) stampTime(image, time);
  return image;
}

void SceneRecorder::open(const std::filesystem::path& file, int fps,
                         const VideoSettings& settings) {
  video_.open(file, width(), height(), fps, settings);
}

void SceneRecorder::record(const scene::Kinematics& kinematics, double time,
                           std::optional<double> colour) {
  pose(kinematics, colour);
  video_.addFrame(render(time));
}

void SceneRecorder::recordRendered(const scene::Kinematics& kinematics, RgbImage frame, double time,
                                   std::optional<double> colour) {
  if (frame.width() != width() || frame.height() != height()) {
    throw std::invalid_argument("SceneRecorder: a " + std::to_string(frame.width()) + "x" +
                                std::to_string(frame.height()) + " frame cannot go into a " +
                                std::to_string(width()) + "x" + std::to_string(height()) +
                                " video");
  }
  pose(kinematics, colour);
  if (overlays_.timeStamp) stampTime(frame, time);
  video_.addFrame(std::move(frame));
}

}  // namespace bondsim::render
