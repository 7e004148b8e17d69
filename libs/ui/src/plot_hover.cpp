#include "plot_hover.h"

#include <QChart>
#include <QChartView>
#include <QEvent>
#include <QGraphicsLineItem>
#include <QLabel>
#include <QMouseEvent>
#include <QPen>
#include <algorithm>

namespace bondsim::ui {

PlotHover::PlotHover(QChartView* view, std::function<QString(QPointF)> textAt)
    : QObject(view),
      view_(view),
      textAt_(std::move(textAt)),
      vertical_(new QGraphicsLineItem(view->chart())),
      horizontal_(new QGraphicsLineItem(view->chart())),
      label_(new QLabel(view->viewport())) {
  for (QGraphicsLineItem* line : {vertical_, horizontal_}) {
    line->setZValue(1000);
    line->hide();
  }
  label_->setObjectName("readout");
  label_->setAutoFillBackground(true);
  label_->setFrameShape(QFrame::Box);
  label_->setMargin(4);
  label_->setAttribute(Qt::WA_TransparentForMouseEvents);
  label_->hide();
  applyPalette();
  view->viewport()->setMouseTracking(true);
  view->viewport()->installEventFilter(this);
}

void PlotHover::applyPalette() {
  QColor ink = view_->palette().color(QPalette::Text);
  ink.setAlpha(150);
  QPen pen(ink, 1, Qt::DashLine);
  pen.setCosmetic(true);
  vertical_->setPen(pen);
  horizontal_->setPen(pen);
  QPalette tip = view_->palette();
  tip.setColor(QPalette::Window, tip.color(QPalette::ToolTipBase));
  tip.setColor(QPalette::WindowText, tip.color(QPalette::ToolTipText));
  label_->setPalette(tip);
}

void PlotHover::showAt(QPoint pos) {
  QChart* chart = view_->chart();
  const QPointF at = chart->mapFromScene(view_->mapToScene(pos));
  const QRectF area = chart->plotArea();
  if (!area.contains(at)) {
    hide();
    return;
  }
  vertical_->setLine(at.x(), area.top(), at.x(), area.bottom());
  horizontal_->setLine(area.left(), at.y(), area.right(), at.y());
  vertical_->show();
  horizontal_->show();
  label_->setText(textAt_(at));
  label_->adjustSize();
  // beside the cursor, kept inside the view
  const QSize room = view_->viewport()->size() - label_->size();
  int x = pos.x() + 14, y = pos.y() + 14;
  if (x > room.width()) x = pos.x() - 14 - label_->width();
  if (y > room.height()) y = pos.y() - 14 - label_->height();
  label_->move(std::max(0, x), std::max(0, y));
  label_->show();
  label_->raise();
}

void PlotHover::hide() {
  vertical_->hide();
  horizontal_->hide();
  label_->hide();
  label_->clear();
}

bool PlotHover::isShown() const {
  return vertical_->isVisible();
}

QString PlotHover::text() const {
  return label_->isVisible() ? label_->text() : QString();
}

bool PlotHover::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() == QEvent::MouseMove)
    showAt(static_cast<QMouseEvent*>(event)->position().toPoint());
  else if (event->type() == QEvent::Leave)
    hide();
  return QObject::eventFilter(watched, event);
}

}  // namespace bondsim::ui
