#include "diagram_view.h"

#include <QDragEnterEvent>
#include <QMimeData>
#include <QScrollBar>
#include <QWheelEvent>
#include <algorithm>

namespace bondsim::modeller {

DiagramView::DiagramView(QGraphicsScene* scene, QWidget* parent) : QGraphicsView(scene, parent) {
  setDragMode(RubberBandDrag);
  setRenderHint(QPainter::Antialiasing);
  setAcceptDrops(true);
  setTransformationAnchor(AnchorUnderMouse);
  setViewportUpdateMode(FullViewportUpdate);
}

void DiagramView::zoomBy(double factor) {
  fitted_ = false;
  const double next = zoom() * factor;
  if (next < 0.1 || next > 8.0) return;
  scale(factor, factor);
}

double DiagramView::zoom() const {
  return transform().m11();
}

void DiagramView::fitDiagram() {
  const QRectF items = scene()->itemsBoundingRect();
  const QRect port = viewport()->rect().adjusted(kFitMargin, kFitMargin, -kFitMargin, -kFitMargin);
  if (items.isEmpty() || port.width() < 10 || port.height() < 10) return;
  const double z =
      std::min({port.width() / items.width(), port.height() / items.height(), kFitMaxZoom});
  resetTransform();
  scale(z, z);
  centerOn(items.center());
  fitted_ = true;
}

DiagramView::Look DiagramView::look() const {
  return {transform(), mapToScene(viewport()->rect().center()), fitted_};
}

void DiagramView::setLook(const Look& look) {
  if (look.fitted) {
    fitDiagram();
    return;
  }
  setTransform(look.transform);
  centerOn(look.centre);
  fitted_ = false;
}

void DiagramView::resizeEvent(QResizeEvent* event) {
  QGraphicsView::resizeEvent(event);
  if (fitted_) fitDiagram();
}

void DiagramView::wheelEvent(QWheelEvent* event) {
  fitted_ = false;
  if (event->modifiers() & Qt::ControlModifier) {
    zoomBy(event->angleDelta().y() > 0 ? 1.15 : 1 / 1.15);
    event->accept();
    return;
  }
  QGraphicsView::wheelEvent(event);
}

void DiagramView::mousePressEvent(QMouseEvent* event) {
  if (event->button() == Qt::MiddleButton) {
    fitted_ = false;
    // pan: the hand drag wants a left press, so fake one
    setDragMode(ScrollHandDrag);
    QMouseEvent press(event->type(), event->position(), event->globalPosition(), Qt::LeftButton,
                      Qt::LeftButton, event->modifiers());
    QGraphicsView::mousePressEvent(&press);
    return;
  }
  QGraphicsView::mousePressEvent(event);
}

void DiagramView::mouseReleaseEvent(QMouseEvent* event) {
  QGraphicsView::mouseReleaseEvent(event);
  if (dragMode() == ScrollHandDrag) setDragMode(RubberBandDrag);
}

void DiagramView::dragEnterEvent(QDragEnterEvent* event) {
  if (event->mimeData()->hasFormat(kPaletteMimeType))
    event->acceptProposedAction();
  else
    QGraphicsView::dragEnterEvent(event);
}

void DiagramView::dragMoveEvent(QDragMoveEvent* event) {
  if (event->mimeData()->hasFormat(kPaletteMimeType))
    event->acceptProposedAction();
  else
    QGraphicsView::dragMoveEvent(event);
}

void DiagramView::dropEvent(QDropEvent* event) {
  if (!event->mimeData()->hasFormat(kPaletteMimeType)) {
    QGraphicsView::dropEvent(event);
    return;
  }
  const QString item = QString::fromUtf8(event->mimeData()->data(kPaletteMimeType));
  Q_EMIT paletteItemDropped(item, mapToScene(event->position().toPoint()));
  event->acceptProposedAction();
}

}  // namespace bondsim::modeller
