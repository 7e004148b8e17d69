#pragma once

#include <vtkSmartPointer.h>

#include <QWidget>
#include <memory>
#include <optional>

#include "bondsim/render/camera_view.h"
#include "bondsim/render/colour_bar.h"
#include "bondsim/render/follow_camera.h"
#include "bondsim/render/probe_trace.h"
#include "follow_target.h"

class vtkOrientationMarkerWidget;

namespace bondsim::render {
class SceneActors;
}
namespace bondsim::ui {
class VtkWidget;
}

namespace bondsim::viewer {

class LiveScene;

/// the 3D document window: a VTK view (trackball camera, axes marker) of one resolved scene
class SceneView : public QWidget {
  Q_OBJECT

 public:
  /// an empty view
  explicit SceneView(QWidget* parent = nullptr);
  ~SceneView() override;

  /// replaces the actors by those of `scene` (one per render element) and resets the camera
  void showScene(const LiveScene& scene);
  /// replaces the actors by those of the edited `scene`, keeping the camera and the trace (a
  /// trace whose probe is gone starts afresh on the first probe); the first scene is shown as
  /// showScene does
  void replaceScene(const LiveScene& scene);
  /// moves the actors to the scene's current joint values (transforms only) and repaints
  void updateTransforms(const LiveScene& scene);
  /// moves the camera to a standard viewpoint, fitted to the scene and zoomed by `zoom`
  void setCameraView(render::CameraView view, double zoom = 1.0);
  /// the number of visible objects
  int actorCount() const;
  /// the scene's actors; nullptr before showScene
  const render::SceneActors* actors() const { return actors_.get(); }
  /// the embedded VTK widget
  ui::VtkWidget* vtkWidget() const { return vtk_; }

  /// follows probe `index` (SceneInstance::probes; -1: none) with the trace, starting afresh
  void setTraceProbe(int index);
  /// the probe the trace follows; -1 for none
  int traceProbe() const { return traceProbe_; }
  /// shows or hides the trace (points are collected either way)
  void setTraceVisible(bool visible);
  /// forgets the trace's points
  void clearTrace();
  /// the live view's probe trace (View > Show Probe Trace)
  const render::ProbeTrace& trace() const { return trace_; }
  /// the view's size in device pixels, what a screenshot of it holds
  QSize pixelSize() const;
  /// the colour bar of a coloured trace (shown with the trace when the scene's session names a
  /// trace colour channel)
  const render::ColourBar& colourBar() const { return bar_; }

  /// View > Follow: keeps `target` of `scene` centred, one damped step per pose (nullopt stops;
  /// the camera stays where it is); the camera jumps to the target first
  void setFollowTarget(const std::optional<FollowTarget>& target, const LiveScene& scene);
  /// the followed element; nullopt when not following
  const std::optional<FollowTarget>& followTarget() const { return follow_; }
  /// distance, elevation, azimuth and smoothing of the follow camera
  void setFollowSettings(const render::FollowSettings& settings);
  /// the follow camera's settings
  const render::FollowSettings& followSettings() const { return followCamera_.settings(); }
  /// View > Fit to Trace: the iso view fitted to the trace so far (the whole scene without one)
  void fitToTrace();

 protected:
  /// adds the axes marker once the interactor exists
  void showEvent(QShowEvent* event) override;

 private:
  ui::VtkWidget* vtk_;
  std::unique_ptr<render::SceneActors> actors_;
  vtkSmartPointer<vtkOrientationMarkerWidget> axes_;
  render::ProbeTrace trace_;
  int traceProbe_ = -1;
  render::ColourBar bar_;
  std::optional<FollowTarget> follow_;
  render::FollowCamera followCamera_;
  void syncColour(const LiveScene& scene);
  void keepFollowTarget(const LiveScene& scene);
};

/// background colour of every 3D view (r, g, b in 0-1)
inline constexpr double kBackground[3] = {0.93, 0.94, 0.96};

}  // namespace bondsim::viewer
