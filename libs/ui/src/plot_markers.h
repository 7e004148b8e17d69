#pragma once

#include <QPalette>
#include <vector>

#include "bondsim/ui/plot_marker.h"

class QChart;
class QGraphicsLineItem;
class QGraphicsSimpleTextItem;
class QValueAxis;

namespace bondsim::ui {

/// Draws PlotMarkers on a chart: a dashed vertical line across the plot area at each marker's
/// x, its label at the top; markers outside the x axis's range are hidden.
class PlotMarkers {
 public:
  /// Markers drawn on `chart` against its x axis `x` (both must outlive this).
  PlotMarkers(QChart* chart, QValueAxis* x);
  ~PlotMarkers();
  PlotMarkers(const PlotMarkers&) = delete;
  PlotMarkers& operator=(const PlotMarkers&) = delete;
  /// Adds one and draws it.
  void add(const PlotMarker& marker);
  /// Removes all.
  void clear();
  /// Every marker, in the order added.
  const std::vector<PlotMarker>& markers() const { return markers_; }
  /// Places the lines and labels for the current plot area and x range.
  void layout();
  /// Colours from `palette` (the text colour, half transparent for the line).
  void applyPalette(const QPalette& palette);

 private:
  struct Item {
    QGraphicsLineItem* line;
    QGraphicsSimpleTextItem* text;
  };
  void style(Item& item) const;

  QChart* chart_;
  QValueAxis* x_;
  QPalette palette_;
  std::vector<PlotMarker> markers_;
  std::vector<Item> items_;
};

}  // namespace bondsim::ui
