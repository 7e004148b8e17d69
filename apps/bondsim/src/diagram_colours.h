#pragma once

#include <QColor>

class QGraphicsItem;
class QPalette;

namespace bondsim::modeller {

/// The colours the diagram is drawn in, made from a palette, so that a dark palette gives a
/// dark canvas with light ink (nothing is fixed black on white).
struct DiagramColours {
  QColor background;  ///< the canvas (the palette's Base)
  QColor grid;        ///< grid dots, a little off the background
  QColor ink;         ///< symbols, names and bonds (the palette's Text)
  QColor portInk;     ///< port stubs and arrows, softer than the ink
  QColor selected;    ///< selected items (the palette's Highlight)
  QColor signal;      ///< signal lines, green that reads on the background
  QColor hot;         ///< a port or label an error points at, red that reads on the background
  QColor wordFill;    ///< the body of word models, warm, near the background
  QColor blockFill;   ///< the body of signal blocks, cool, near the background
  QColor portFill;    ///< document ports' boxes
  QColor boundary;    ///< the frame of a sub-document
};

/// The diagram's colours for `palette` (its active group).
DiagramColours diagramColours(const QPalette& palette);

/// The diagram's colours for the scene `item` is in (the application's palette without one).
DiagramColours diagramColours(const QGraphicsItem& item);

/// `a` moved towards `b` by `t` (0 gives a, 1 gives b).
QColor mixColours(const QColor& a, const QColor& b, double t);

}  // namespace bondsim::modeller
