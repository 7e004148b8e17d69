// the colour bar beside a coloured probe trace: the map, its title with units, tick labels
#pragma once

#include <vtkSmartPointer.h>

#include <vector>

#include "bondsim/render/colour_scale.h"

class vtkActor2D;
class vtkPolyData;
class vtkRenderer;
class vtkTextActor;

namespace bondsim::render {

/// A vertical colour bar at the right edge of a view (2D actors in normalised viewport
/// coordinates, so it keeps its place at any size): the colours of colourAt() from min (bottom)
/// to max (top), an outline, the scale's title above it and five tick labels beside it, on a
/// light half-transparent panel. The
/// labels are written by tickText(), so they do not depend on the locale.
class ColourBar {
 public:
  /// a hidden bar for `scale` (its range may be changed later by setRange)
  explicit ColourBar(const ColourScale& scale = {});
  ~ColourBar();
  /// not copyable (the actors are shared with a renderer)
  ColourBar(const ColourBar&) = delete;
  /// not copyable
  ColourBar& operator=(const ColourBar&) = delete;

  /// the title and range
  void setScale(const ColourScale& scale);
  /// the range the labels show (the scale's units); min == max shows one label
  void setRange(double min, double max);
  /// text size for a view `heightPx` pixels high (about 1/40 of it, at least 12 px)
  void setViewHeight(int heightPx);
  /// shows or hides every part
  void setVisible(bool visible);
  /// true when shown
  bool isVisible() const { return visible_; }
  /// adds every part to `renderer`
  void addTo(vtkRenderer* renderer) const;
  /// removes every part from `renderer`
  void removeFrom(vtkRenderer* renderer) const;
  /// the title shown
  const std::string& title() const { return scale_.title; }
  /// the tick labels shown, bottom first
  std::vector<std::string> labels() const;

  /// where the bar's colours are drawn, normalised viewport coordinates (x0, y0, x1, y1)
  static constexpr double kBox[4] = {0.935, 0.20, 0.960, 0.80};

 private:
  ColourScale scale_;
  bool visible_ = false;
  vtkSmartPointer<vtkActor2D> backdrop_;
  vtkSmartPointer<vtkActor2D> bar_;
  vtkSmartPointer<vtkActor2D> outline_;
  vtkSmartPointer<vtkTextActor> titleActor_;
  std::vector<vtkSmartPointer<vtkTextActor>> tickActors_;
};

}  // namespace bondsim::render
