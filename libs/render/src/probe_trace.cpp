#include "bondsim/render/probe_trace.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

namespace bondsim::render {

ProbeTrace::ProbeTrace(const TraceStyle& style)
    : style_(style),
      vtkPoints_(vtkSmartPointer<vtkPoints>::New()),
      lines_(vtkSmartPointer<vtkCellArray>::New()),
      data_(vtkSmartPointer<vtkPolyData>::New()),
      actor_(vtkSmartPointer<vtkActor>::New()) {
  data_->SetPoints(vtkPoints_);
  data_->SetLines(lines_);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(data_);
  actor_->SetMapper(mapper);
  // a flat colour whatever the lights, and no say in where the camera fits the scene
  actor_->GetProperty()->SetColor(style_.rgb[0], style_.rgb[1], style_.rgb[2]);
  actor_->GetProperty()->SetLighting(false);
  actor_->GetProperty()->SetLineWidth(static_cast<float>(style_.lineWidth));
  actor_->SetUseBounds(false);
  actor_->SetPickable(false);
}

ProbeTrace::~ProbeTrace() = default;

void ProbeTrace::addPoint(const std::array<double, 3>& world) {
  if (!points_.empty() && points_.back() == world) return;
  points_.push_back(world);
  const vtkIdType id = vtkPoints_->InsertNextPoint(world[0], world[1], world[2] + style_.lift);
  // one segment from the previous point: appending never rebuilds the line
  if (id > 0) {
    const vtkIdType segment[2] = {id - 1, id};
    lines_->InsertNextCell(2, segment);
  }
  vtkPoints_->Modified();
  lines_->Modified();
  data_->Modified();
}

void ProbeTrace::setPoints(const std::vector<std::array<double, 3>>& world) {
  clear();
  for (const auto& p : world) addPoint(p);
}

void ProbeTrace::clear() {
  points_.clear();
  vtkPoints_->Reset();
  lines_->Reset();
  vtkPoints_->Modified();
  lines_->Modified();
  data_->Modified();
}

void ProbeTrace::setVisible(bool visible) {
  actor_->SetVisibility(visible ? 1 : 0);
}

bool ProbeTrace::isVisible() const {
  return actor_->GetVisibility() != 0;
}

vtkActor* ProbeTrace::actor() const {
  return actor_;
}

void ProbeTrace::addTo(vtkRenderer* renderer) const {
  renderer->AddActor(actor_);
}

}  // namespace bondsim::render
