#include "bondsim/render/camera_view.h"

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <algorithm>

namespace bondsim::render {

std::optional<CameraView> parseCameraView(std::string_view text) {
  if (text == "iso") return CameraView::Iso;
  if (text == "top") return CameraView::Top;
  if (text == "front") return CameraView::Front;
  return std::nullopt;
}

void applyCameraView(vtkRenderer* renderer, CameraView view) {
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  switch (view) {
    case CameraView::Iso:
      camera->SetPosition(1.0, -1.0, 0.8);
      camera->SetViewUp(0.0, 0.0, 1.0);
      break;
    case CameraView::Top:
      camera->SetPosition(0.0, 0.0, 1.0);
      camera->SetViewUp(0.0, 1.0, 0.0);
      break;
    case CameraView::Front:
      camera->SetPosition(0.0, -1.0, 0.0);
      camera->SetViewUp(0.0, 0.0, 1.0);
      break;
  }
  // keep the direction, fit the distance to the visible bounds
  renderer->ResetCamera();
  renderer->ResetCameraClippingRange();
}

void fitCamera(vtkRenderer* renderer, const std::vector<std::array<double, 3>>& points,
               double minExtent) {
  if (points.size() < 2) {
    applyCameraView(renderer, CameraView::Iso);
    return;
  }
  double bounds[6] = {points[0][0], points[0][0], points[0][1],
                      points[0][1], points[0][2], points[0][2]};
  for (const auto& p : points) {
    for (int i = 0; i < 3; ++i) {
      bounds[2 * i] = std::min(bounds[2 * i], p[i]);
      bounds[2 * i + 1] = std::max(bounds[2 * i + 1], p[i]);
    }
  }
  // a margin of a tenth on every side, and never less than minExtent across
  for (int i = 0; i < 3; ++i) {
    const double centre = 0.5 * (bounds[2 * i] + bounds[2 * i + 1]);
    const double half = std::max(0.6 * (bounds[2 * i + 1] - bounds[2 * i]), 0.5 * minExtent);
    bounds[2 * i] = centre - half;
    bounds[2 * i + 1] = centre + half;
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(1.0, -1.0, 0.8);
  camera->SetViewUp(0.0, 0.0, 1.0);
  renderer->ResetCamera(bounds);
  renderer->ResetCameraClippingRange();
}

}  // namespace bondsim::render
