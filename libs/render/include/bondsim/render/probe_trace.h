// the path a probe has travelled, drawn in the 3D scene as one unlit polyline
#pragma once

#include <vtkSmartPointer.h>

#include <array>
#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "bondsim/render/colour_scale.h"

class vtkActor;
class vtkCellArray;
class vtkDoubleArray;
class vtkLookupTable;
class vtkPoints;
class vtkPolyData;
class vtkRenderer;

namespace bondsim::render {

/// How a probe trace looks.
struct TraceStyle {
  std::array<double, 3> rgb{0.85, 0.10, 0.10};  ///< line colour, red, green, blue in 0-1
  double lineWidth = 3.0;                       ///< px
  double lift = 0.005;  ///< m added to every point's world z, so a path on the floor stays visible
};

/// A polyline of a probe's past world positions (the path of Fig. 26), as a VTK actor that does
/// not count for camera fitting. Each new point adds one segment; nothing is rebuilt. With a
/// colour scale, each point carries a scalar and the line is coloured by colourAt() over the
/// scale's range (or the range of the values so far), interpolated along each segment.
class ProbeTrace {
 public:
  /// An empty trace.
  explicit ProbeTrace(const TraceStyle& style = {});
  ~ProbeTrace();
  /// not copyable (the actor is shared with a renderer)
  ProbeTrace(const ProbeTrace&) = delete;
  /// not copyable
  ProbeTrace& operator=(const ProbeTrace&) = delete;

  /// Appends a world position (m); a point equal to the last one is skipped.
  void addPoint(const std::array<double, 3>& world);
  /// Appends a world position (m) with its scalar value (the colour scale's units).
  void addPoint(const std::array<double, 3>& world, double value);
  /// Replaces every point (world positions, m); `values` is empty or one per point.
  void setPoints(const std::vector<std::array<double, 3>>& world,
                 const std::vector<double>& values = {});
  /// Removes every point.
  void clear();
  /// The points so far, oldest first (world positions, m, without the lift).
  const std::vector<std::array<double, 3>>& points() const { return points_; }
  /// Number of points.
  std::size_t size() const { return points_.size(); }
  /// The scalar of every point so far (empty while not coloured).
  const std::vector<double>& values() const { return values_; }

  /// Colours the line by the points' scalars over `scale` (nullopt: one flat colour, the
  /// style's). Points collected so far keep their values.
  void setColourScale(const std::optional<ColourScale>& scale);
  /// The colour scale, nullopt when the line has one colour.
  const std::optional<ColourScale>& colourScale() const { return scale_; }
  /// The range the colours span: the scale's, or the values' so far when it is automatic
  /// (min == max before there are two different values).
  std::pair<double, double> colourRange() const;

  /// Shows or hides the line.
  void setVisible(bool visible);
  /// True when the line is drawn.
  bool isVisible() const;
  /// The style it was made with.
  const TraceStyle& style() const { return style_; }
  /// The actor (add it to a renderer, or use addTo()).
  vtkActor* actor() const;
  /// Adds the actor to `renderer`.
  void addTo(vtkRenderer* renderer) const;

 private:
  TraceStyle style_;
  std::vector<std::array<double, 3>> points_;
  vtkSmartPointer<vtkPoints> vtkPoints_;
  vtkSmartPointer<vtkCellArray> lines_;
  vtkSmartPointer<vtkPolyData> data_;
  vtkSmartPointer<vtkActor> actor_;
  std::vector<double> values_;
  std::optional<ColourScale> scale_;
  double seenMin_ = 0.0;
  double seenMax_ = 0.0;
  vtkSmartPointer<vtkDoubleArray> scalars_;
  vtkSmartPointer<vtkLookupTable> table_;
  void updateColourRange();
};

}  // namespace bondsim::render
