#include "bondsim/render/probe_trace.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkLookupTable.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <algorithm>

namespace bondsim::render {

namespace {

// the colour map as a VTK table of 256 entries
vtkSmartPointer<vtkLookupTable> makeTable() {
  auto table = vtkSmartPointer<vtkLookupTable>::New();
  table->SetNumberOfTableValues(256);
  for (int i = 0; i < 256; ++i) {
    const auto rgb = colourAt(i / 255.0);
    table->SetTableValue(i, rgb[0], rgb[1], rgb[2], 1.0);
  }
  table->Build();
  return table;
}

}  // namespace

ProbeTrace::ProbeTrace(const TraceStyle& style)
    : style_(style),
      vtkPoints_(vtkSmartPointer<vtkPoints>::New()),
      lines_(vtkSmartPointer<vtkCellArray>::New()),
      data_(vtkSmartPointer<vtkPolyData>::New()),
      actor_(vtkSmartPointer<vtkActor>::New()),
      scalars_(vtkSmartPointer<vtkDoubleArray>::New()),
      table_(makeTable()) {
  data_->SetPoints(vtkPoints_);
  data_->SetLines(lines_);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(data_);
  mapper->SetLookupTable(table_);
  mapper->SetScalarModeToUsePointData();
  mapper->InterpolateScalarsBeforeMappingOn();
  mapper->ScalarVisibilityOff();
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
  addPoint(world, values_.empty() ? 0.0 : values_.back());
}

void ProbeTrace::addPoint(const std::array<double, 3>& world, double value) {
  if (!points_.empty() && points_.back() == world) return;
  points_.push_back(world);
  const vtkIdType id = vtkPoints_->InsertNextPoint(world[0], world[1], world[2] + style_.lift);
  // one segment from the previous point: appending never rebuilds the line
  if (id > 0) {
    const vtkIdType segment[2] = {id - 1, id};
    lines_->InsertNextCell(2, segment);
  }
  if (scale_) {
    values_.push_back(value);
    scalars_->InsertNextValue(value);
    seenMin_ = values_.size() == 1 ? value : std::min(seenMin_, value);
    seenMax_ = values_.size() == 1 ? value : std::max(seenMax_, value);
    scalars_->Modified();
    updateColourRange();
  }
  vtkPoints_->Modified();
  lines_->Modified();
  data_->Modified();
}

void ProbeTrace::setPoints(const std::vector<std::array<double, 3>>& world,
                           const std::vector<double>& values) {
  clear();
  for (std::size_t i = 0; i < world.size(); ++i) {
    if (i < values.size()) {
      addPoint(world[i], values[i]);
    } else {
      addPoint(world[i]);
    }
  }
}

void ProbeTrace::clear() {
  points_.clear();
  values_.clear();
  vtkPoints_->Reset();
  lines_->Reset();
  scalars_->Reset();
  vtkPoints_->Modified();
  lines_->Modified();
  scalars_->Modified();
  data_->Modified();
  updateColourRange();
}

void ProbeTrace::setColourScale(const std::optional<ColourScale>& scale) {
  scale_ = scale;
  auto* mapper = static_cast<vtkPolyDataMapper*>(actor_->GetMapper());
  if (!scale_) {
    data_->GetPointData()->SetScalars(nullptr);
    mapper->ScalarVisibilityOff();
    values_.clear();
    scalars_->Reset();
  } else {
    // points collected without values take the first value to come (0 until then)
    values_.resize(points_.size(), values_.empty() ? 0.0 : values_.back());
    scalars_->Reset();
    for (double v : values_) scalars_->InsertNextValue(v);
    if (!values_.empty()) {
      seenMin_ = *std::min_element(values_.begin(), values_.end());
      seenMax_ = *std::max_element(values_.begin(), values_.end());
    }
    data_->GetPointData()->SetScalars(scalars_);
    mapper->ScalarVisibilityOn();
  }
  updateColourRange();
  data_->Modified();
}

std::pair<double, double> ProbeTrace::colourRange() const {
  if (!scale_) return {0.0, 0.0};
  if (!scale_->automatic()) return {scale_->min, scale_->max};
  if (values_.empty()) return {0.0, 0.0};
  return {seenMin_, seenMax_};
}

void ProbeTrace::updateColourRange() {
  auto [lo, hi] = colourRange();
  if (!(lo < hi)) hi = lo + 1.0;  // one value so far: drawn in the first colour
  table_->SetTableRange(lo, hi);
  static_cast<vtkPolyDataMapper*>(actor_->GetMapper())->SetScalarRange(lo, hi);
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
