#include "bondsim/render/colour_bar.h"

#include <vtkActor2D.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCoordinate.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty2D.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>

namespace bondsim::render {

namespace {

constexpr int kSteps = 64;  // colour bands of the bar
constexpr int kTicks = 5;

vtkSmartPointer<vtkActor2D> viewportActor(vtkPolyData* data) {
  vtkNew<vtkCoordinate> normalised;
  normalised->SetCoordinateSystemToNormalizedViewport();
  vtkNew<vtkPolyDataMapper2D> mapper;
  mapper->SetInputData(data);
  mapper->SetTransformCoordinate(normalised);
  auto actor = vtkSmartPointer<vtkActor2D>::New();
  actor->SetMapper(mapper);
  return actor;
}

// kSteps quads from the bottom of kBox to its top, each in its colour
vtkSmartPointer<vtkActor2D> makeBar() {
  const double* b = ColourBar::kBox;
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> quads;
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetNumberOfComponents(3);
  for (int k = 0; k <= kSteps; ++k) {
    const double y = b[1] + (b[3] - b[1]) * k / kSteps;
    points->InsertNextPoint(b[0], y, 0.0);
    points->InsertNextPoint(b[2], y, 0.0);
  }
  for (int k = 0; k < kSteps; ++k) {
    const vtkIdType quad[4] = {2 * k, 2 * k + 1, 2 * k + 3, 2 * k + 2};
    quads->InsertNextCell(4, quad);
    const auto rgb = colourAt((k + 0.5) / kSteps);
    colours->InsertNextTuple3(rgb[0] * 255.0, rgb[1] * 255.0, rgb[2] * 255.0);
  }
  vtkNew<vtkPolyData> data;
  data->SetPoints(points);
  data->SetPolys(quads);
  data->GetCellData()->SetScalars(colours);
  auto actor = viewportActor(data);
  auto* mapper = static_cast<vtkPolyDataMapper2D*>(actor->GetMapper());
  mapper->SetColorModeToDirectScalars();
  mapper->ScalarVisibilityOn();
  return actor;
}

// a light, half-transparent panel behind the bar, title and labels: legible on any floor
vtkSmartPointer<vtkActor2D> makeBackdrop() {
  const double* b = ColourBar::kBox;
  const double x0 = b[0] - 0.115;
  const double x1 = 0.995;
  const double y0 = b[1] - 0.05;
  const double y1 = b[3] + 0.10;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(x0, y0, 0.0);
  points->InsertNextPoint(x1, y0, 0.0);
  points->InsertNextPoint(x1, y1, 0.0);
  points->InsertNextPoint(x0, y1, 0.0);
  vtkNew<vtkCellArray> quad;
  const vtkIdType corners[4] = {0, 1, 2, 3};
  quad->InsertNextCell(4, corners);
  vtkNew<vtkPolyData> data;
  data->SetPoints(points);
  data->SetPolys(quad);
  auto actor = viewportActor(data);
  actor->GetProperty()->SetColor(1.0, 1.0, 1.0);
  actor->GetProperty()->SetOpacity(0.8);
  return actor;
}

vtkSmartPointer<vtkActor2D> makeOutline() {
  const double* b = ColourBar::kBox;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(b[0], b[1], 0.0);
  points->InsertNextPoint(b[2], b[1], 0.0);
  points->InsertNextPoint(b[2], b[3], 0.0);
  points->InsertNextPoint(b[0], b[3], 0.0);
  vtkNew<vtkCellArray> lines;
  const vtkIdType loop[5] = {0, 1, 2, 3, 0};
  lines->InsertNextCell(5, loop);
  vtkNew<vtkPolyData> data;
  data->SetPoints(points);
  data->SetLines(lines);
  auto actor = viewportActor(data);
  actor->GetProperty()->SetColor(0.15, 0.15, 0.15);
  actor->GetProperty()->SetLineWidth(1.0F);
  return actor;
}

vtkSmartPointer<vtkTextActor> makeText(int justification) {
  auto text = vtkSmartPointer<vtkTextActor>::New();
  text->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  vtkTextProperty* p = text->GetTextProperty();
  p->SetColor(0.1, 0.1, 0.1);
  p->SetFontFamilyToArial();
  p->SetJustification(justification);
  p->SetVerticalJustificationToCentered();
  p->SetFontSize(16);
  return text;
}

}  // namespace

ColourBar::ColourBar(const ColourScale& scale)
    : backdrop_(makeBackdrop()),
      bar_(makeBar()),
      outline_(makeOutline()),
      titleActor_(makeText(VTK_TEXT_RIGHT)) {
  titleActor_->SetPosition(kBox[2], kBox[3] + 0.05);
  titleActor_->GetTextProperty()->BoldOn();
  for (int k = 0; k < kTicks; ++k) {
    auto tick = makeText(VTK_TEXT_RIGHT);
    tick->SetPosition(kBox[0] - 0.006, kBox[1] + (kBox[3] - kBox[1]) * k / (kTicks - 1));
    tickActors_.push_back(tick);
  }
  setScale(scale);
  setVisible(false);
}

ColourBar::~ColourBar() = default;

void ColourBar::setScale(const ColourScale& scale) {
  scale_ = scale;
  titleActor_->SetInput(scale_.title.c_str());
  setRange(scale_.min, scale_.max);
}

void ColourBar::setRange(double min, double max) {
  const auto ticks = tickValues(min, max, kTicks);
  for (int k = 0; k < kTicks; ++k) {
    // a flat range has one value: it is shown once, at the bottom
    const bool shown = min < max || k == 0;
    tickActors_[k]->SetInput(shown ? tickText(ticks[k]).c_str() : "");
  }
}

void ColourBar::setViewHeight(int heightPx) {
  const int size = std::max(12, heightPx / 40);
  titleActor_->GetTextProperty()->SetFontSize(size);
  for (auto& t : tickActors_) t->GetTextProperty()->SetFontSize(size);
}

void ColourBar::setVisible(bool visible) {
  visible_ = visible;
  const int v = visible ? 1 : 0;
  backdrop_->SetVisibility(v);
  bar_->SetVisibility(v);
  outline_->SetVisibility(v);
  titleActor_->SetVisibility(v);
  for (auto& t : tickActors_) t->SetVisibility(v);
}

void ColourBar::addTo(vtkRenderer* renderer) const {
  renderer->AddActor2D(backdrop_);
  renderer->AddActor2D(bar_);
  renderer->AddActor2D(outline_);
  renderer->AddActor2D(titleActor_);
  for (const auto& t : tickActors_) renderer->AddActor2D(t);
}

void ColourBar::removeFrom(vtkRenderer* renderer) const {
  renderer->RemoveActor2D(backdrop_);
  renderer->RemoveActor2D(bar_);
  renderer->RemoveActor2D(outline_);
  renderer->RemoveActor2D(titleActor_);
  for (const auto& t : tickActors_) renderer->RemoveActor2D(t);
}

std::vector<std::string> ColourBar::labels() const {
  std::vector<std::string> out;
  for (const auto& t : tickActors_) out.emplace_back(t->GetInput() ? t->GetInput() : "");
  return out;
}

}  // namespace bondsim::render
