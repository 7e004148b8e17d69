#pragma once

// the legend of Model > Power Flow: the colour scale of the bonds' mean |power|, in watts

#include <QGraphicsItem>
#include <QString>

namespace bondsim::modeller {

/// A colour bar from 0 W to `max` W under the title "mean |power| over the last run [W]", with the
/// scale's ends and middle written below it.
class PowerLegend : public QGraphicsItem {
 public:
  /// A legend for bonds coloured on the scale 0 to `max` [W] by a run of `duration` seconds.
  PowerLegend(double max, double duration);
  /// The bar, its title and its labels.
  QRectF boundingRect() const override;
  /// Draws them in the diagram's colours.
  void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;
  /// The top of the scale [W].
  double maximum() const { return max_; }
  /// The title, e.g. "mean |power| over the last run (0.03 s) [W]".
  QString title() const;
  /// Label `i` of the scale (0: "0 W", 1: the middle, 2: the top, e.g. "0.0104 W").
  QString label(int i) const;

 private:
  double max_;
  double duration_;
};

}  // namespace bondsim::modeller
