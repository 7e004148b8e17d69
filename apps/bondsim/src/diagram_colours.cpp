#include "diagram_colours.h"

#include <QApplication>
#include <QGraphicsItem>
#include <QGraphicsScene>
#include <QPalette>

namespace bondsim::modeller {

QColor mixColours(const QColor& a, const QColor& b, double t) {
  const auto mix = [t](float x, float y) { return static_cast<float>(x + t * (y - x)); };
  return QColor::fromRgbF(mix(a.redF(), b.redF()), mix(a.greenF(), b.greenF()),
                          mix(a.blueF(), b.blueF()));
}

DiagramColours diagramColours(const QPalette& palette) {
  const QColor base = palette.color(QPalette::Base), text = palette.color(QPalette::Text);
  const bool dark = base.lightness() < 128;
  DiagramColours c;
  c.background = base;
  c.grid = mixColours(base, text, 0.13);
  c.ink = mixColours(text, base, 0.08);
  c.portInk = mixColours(text, base, 0.35);
  c.selected = palette.color(QPalette::Highlight);
  c.signal = dark ? QColor(110, 200, 120) : QColor(20, 120, 40);
  c.hot = dark ? QColor(255, 100, 100) : QColor(220, 30, 30);
  c.wordFill = mixColours(base, QColor(255, 215, 110), dark ? 0.16 : 0.14);
  c.blockFill = mixColours(base, QColor(110, 165, 255), dark ? 0.18 : 0.1);
  c.portFill = mixColours(base, text, 0.1);
  c.boundary = mixColours(base, text, 0.65);
  return c;
}

DiagramColours diagramColours(const QGraphicsItem& item) {
  return diagramColours(item.scene() != nullptr ? item.scene()->palette()
                                                : QApplication::palette());
}

}  // namespace bondsim::modeller
