#include "power_legend.h"

#include <QLinearGradient>
#include <QPainter>

#include "diagram_colours.h"
#include "power_flow.h"

namespace bondsim::modeller {

namespace {

constexpr double kBarWidth = 240.0, kBarHeight = 14.0, kTitleHeight = 20.0;

// three significant digits, '.' as the decimal point in every locale
QString watts(double value) {
  return QString::number(value, 'g', 3) + " W";
}

}  // namespace

PowerLegend::PowerLegend(double max, double duration) : max_(max), duration_(duration) {}

QRectF PowerLegend::boundingRect() const {
  return QRectF(-4, -4, kBarWidth + 80, kTitleHeight + kBarHeight + 30);
}

QString PowerLegend::title() const {
  return QStringLiteral("mean |power| over the last run (%1 s) [W]")
      .arg(QString::number(duration_, 'g', 4));
}

QString PowerLegend::label(int i) const {
  return watts(i == 0 ? 0.0 : i == 1 ? 0.5 * max_ : max_);
}

void PowerLegend::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
  const DiagramColours colours = diagramColours(*this);
  painter->setRenderHint(QPainter::Antialiasing);
  painter->setPen(colours.ink);
  painter->drawText(QRectF(0, 0, kBarWidth + 80, kTitleHeight), Qt::AlignLeft | Qt::AlignVCenter,
                    title());
  QLinearGradient gradient(0, 0, kBarWidth, 0);
  for (int k = 0; k <= 10; ++k) gradient.setColorAt(k / 10.0, powerColour(colours, k / 10.0, 1.0));
  const QRectF bar(0, kTitleHeight, kBarWidth, kBarHeight);
  painter->fillRect(bar, gradient);
  painter->setPen(QPen(colours.portInk, 1.0));
  painter->drawRect(bar);
  painter->setPen(colours.ink);
  for (int i = 0; i < 3; ++i) {
    const double x = i * kBarWidth / 2;
    painter->drawLine(QPointF(x, bar.bottom()), QPointF(x, bar.bottom() + 4));
    // the ends' labels inside the bar's width, the middle one centred under its tick
    const QRectF box(i == 0 ? 0.0 : i == 1 ? x - 50 : x - 100, bar.bottom() + 5, 100, 18);
    const int align = i == 0 ? Qt::AlignLeft : i == 1 ? Qt::AlignHCenter : Qt::AlignRight;
    painter->drawText(box, align | Qt::AlignTop, label(i));
  }
}

}  // namespace bondsim::modeller
