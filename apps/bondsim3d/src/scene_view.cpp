#include "scene_view.h"

#include <vtkAxesActor.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkOrientationMarkerWidget.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <QVBoxLayout>
#include <stdexcept>

#include "bondsim/render/scene_actors.h"
#include "bondsim/ui/vtk_widget.h"
#include "live_scene.h"

namespace bondsim::viewer {

SceneView::SceneView(QWidget* parent) : QWidget(parent), vtk_(new ui::VtkWidget(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(vtk_);
  vtk_->renderer()->SetBackground(kBackground[0], kBackground[1], kBackground[2]);
  // a click into the view takes the keyboard from the tree (Home, Space, ... act on the view)
  vtk_->setFocusPolicy(Qt::ClickFocus);
  trace_.setVisible(false);
  bar_.addTo(vtk_->renderer());
}

SceneView::~SceneView() {
  if (axes_) axes_->SetEnabled(0);
}

void SceneView::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  // the axes marker needs the interactor, which the widget ties to its render window
  if (axes_) return;
  vtkRenderWindowInteractor* interactor = vtk_->renderWindow()->GetInteractor();
  if (interactor == nullptr) return;
  vtkNew<vtkAxesActor> triad;
  axes_ = vtkSmartPointer<vtkOrientationMarkerWidget>::New();
  axes_->SetOrientationMarker(triad);
  axes_->SetInteractor(interactor);
  axes_->SetViewport(0.0, 0.0, 0.18, 0.18);
  axes_->SetEnabled(1);
  axes_->InteractiveOff();
}

void SceneView::showScene(const LiveScene& scene) {
  auto fresh = std::make_unique<render::SceneActors>(scene.instance(), scene.kinematics());
  vtk_->renderer()->RemoveAllViewProps();
  fresh->addTo(vtk_->renderer());
  actors_ = std::move(fresh);
  // a new scene: the trace starts afresh, on the first probe unless one was chosen that exists
  trace_.addTo(vtk_->renderer());
  bar_.addTo(vtk_->renderer());
  const int probes = static_cast<int>(scene.instance().probes.size());
  if (traceProbe_ >= probes || traceProbe_ < 0) traceProbe_ = probes > 0 ? 0 : -1;
  trace_.clear();
  syncColour(scene);
  render::applyCameraView(vtk_->renderer(), render::CameraView::Iso);
  keepFollowTarget(scene);
  vtk_->update();
}

void SceneView::replaceScene(const LiveScene& scene) {
  if (!actors_) {
    showScene(scene);
    return;
  }
  // only the geometry that the edit changed is built again
  auto fresh =
      std::make_unique<render::SceneActors>(scene.instance(), scene.kinematics(), *actors_);
  for (const render::SceneActor& a : actors_->actors()) vtk_->renderer()->RemoveActor(a.actor);
  fresh->addTo(vtk_->renderer());
  actors_ = std::move(fresh);
  const int probes = static_cast<int>(scene.instance().probes.size());
  if (traceProbe_ >= probes || traceProbe_ < 0) {
    traceProbe_ = probes > 0 ? 0 : -1;
    trace_.clear();
  }
  keepFollowTarget(scene);
  vtk_->renderer()->ResetCameraClippingRange();
  vtk_->update();
}

// the scene's session decides whether the trace is coloured, and by what
void SceneView::syncColour(const LiveScene& scene) {
  const auto& wanted = scene.traceColour();
  const auto& shown = trace_.colourScale();
  const bool same = wanted.has_value() == shown.has_value() &&
                    (!wanted || (wanted->title == shown->title && wanted->min == shown->min &&
                                 wanted->max == shown->max));
  if (!same) {
    trace_.setColourScale(wanted);
    if (wanted) bar_.setScale(*wanted);
  }
  bar_.setVisible(wanted.has_value() && trace_.isVisible() && traceProbe_ >= 0);
  bar_.setViewHeight(pixelSize().height());
}

// a follow target survives a rebuilt scene when its path is still there
void SceneView::keepFollowTarget(const LiveScene& scene) {
  if (!follow_) return;
  try {
    follow_ = findFollowTarget(scene, follow_->path);
    followCamera_.reset(followPoint(scene, *follow_));
    followCamera_.apply(vtk_->renderer()->GetActiveCamera());
    vtk_->renderer()->ResetCameraClippingRange();
  } catch (const std::runtime_error&) {
    follow_.reset();
  }
}

void SceneView::setFollowTarget(const std::optional<FollowTarget>& target, const LiveScene& scene) {
  follow_ = target;
  if (follow_) {
    followCamera_.reset(followPoint(scene, *follow_));
    followCamera_.apply(vtk_->renderer()->GetActiveCamera());
    vtk_->renderer()->ResetCameraClippingRange();
  }
  vtk_->update();
}

void SceneView::setFollowSettings(const render::FollowSettings& settings) {
  followCamera_.setSettings(settings);
  if (follow_ && followCamera_.started()) {
    followCamera_.apply(vtk_->renderer()->GetActiveCamera());
    vtk_->renderer()->ResetCameraClippingRange();
    vtk_->update();
  }
}

void SceneView::fitToTrace() {
  follow_.reset();
  render::fitCamera(vtk_->renderer(), trace_.points());
  vtk_->update();
}

void SceneView::updateTransforms(const LiveScene& scene) {
  if (!actors_) return;
  actors_->updateTransforms(scene.kinematics());
  syncColour(scene);
  if (traceProbe_ >= 0) {
    const scene::Vec3 p = scene.kinematics().probeWorld(static_cast<size_t>(traceProbe_));
    if (trace_.colourScale() && scene.traceValue()) {
      trace_.addPoint({p.x, p.y, p.z}, *scene.traceValue());
      const auto [lo, hi] = trace_.colourRange();
      bar_.setRange(lo, hi);
    } else {
      trace_.addPoint({p.x, p.y, p.z});
    }
  }
  if (follow_) {
    // one damped step per pose: a frame of the pipe, or a Joints dock change
    followCamera_.step(followPoint(scene, *follow_));
    followCamera_.apply(vtk_->renderer()->GetActiveCamera());
  }
  vtk_->renderer()->ResetCameraClippingRange();
  vtk_->update();
}

void SceneView::setCameraView(render::CameraView view, double zoom) {
  follow_.reset();  // a standard view ends View > Follow
  render::applyCameraView(vtk_->renderer(), view);
  vtk_->renderer()->GetActiveCamera()->Zoom(zoom);
  vtk_->update();
}

int SceneView::actorCount() const {
  return actors_ ? static_cast<int>(actors_->actors().size()) : 0;
}

void SceneView::setTraceProbe(int index) {
  traceProbe_ = index;
  trace_.clear();
  vtk_->update();
}

void SceneView::setTraceVisible(bool visible) {
  trace_.setVisible(visible);
  bar_.setVisible(visible && trace_.colourScale().has_value() && traceProbe_ >= 0);
  vtk_->update();
}

void SceneView::clearTrace() {
  trace_.clear();
  vtk_->update();
}

QSize SceneView::pixelSize() const {
  const double dpr = vtk_->devicePixelRatioF();
  return {static_cast<int>(vtk_->width() * dpr), static_cast<int>(vtk_->height() * dpr)};
}

}  // namespace bondsim::viewer
