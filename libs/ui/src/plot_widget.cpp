#include "bondsim/ui/plot_widget.h"

#include <QChart>
#include <QChartView>
#include <QFile>
#include <QHBoxLayout>
#include <QLineSeries>
#include <QListWidget>
#include <QPainter>
#include <QPixmap>
#include <QSaveFile>
#include <QValueAxis>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include "bondsim/ui/plot_style.h"

namespace bondsim::ui {

namespace {

// locale-independent shortest text of a number
QString numberText(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return QString::fromLatin1(buf, static_cast<int>(r.ptr - buf));
}

QString csvField(const std::string& s) {
  QString q = QString::fromStdString(s);
  if (q.contains(',') || q.contains('"')) q = '"' + q.replace("\"", "\"\"") + '"';
  return q;
}

}  // namespace

PlotWidget::PlotWidget(QWidget* parent)
    : QWidget(parent),
      chart_(new QChart),
      view_(new QChartView(chart_)),
      xAxis_(new QValueAxis),
      yAxis_(new QValueAxis),
      legend_(new QListWidget) {
  chart_->addAxis(xAxis_, Qt::AlignBottom);
  chart_->addAxis(yAxis_, Qt::AlignLeft);
  for (QValueAxis* axis : {xAxis_, yAxis_}) {
    axis->setTickType(QValueAxis::TicksDynamic);
    axis->setTickAnchor(0.0);
    connect(axis, &QValueAxis::rangeChanged, this, [this] { updateTicks(); });
  }
  // our own legend lists every curve, however many, and toggles them
  chart_->legend()->hide();
  view_->setRubberBand(QChartView::RectangleRubberBand);
  view_->setRenderHint(QPainter::Antialiasing);
  legend_->setObjectName("legend");
  legend_->setIconSize(QSize(28, 12));
  legend_->setFrameShape(QFrame::NoFrame);
  legend_->setSelectionMode(QAbstractItemView::NoSelection);
  legend_->setToolTip(tr("Click a curve to hide or show it"));
  connect(legend_, &QListWidget::itemClicked, this, [this](QListWidgetItem* item) {
    const int i = legend_->row(item);
    setSeriesVisible(i, !isSeriesVisible(i));
  });
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  layout->addWidget(view_, 1);
  layout->addWidget(legend_);
  // equal scales depend on the plot area's shape: follow it
  connect(chart_, &QChart::plotAreaChanged, this, [this](const QRectF& area) {
    updateTicks();
    if (!data_.equalAspect || rescaling_ ||
        std::abs(area.width() - lastArea_.width()) + std::abs(area.height() - lastArea_.height()) <
            2)
      return;
    rescale();
  });
}

void PlotWidget::setData(const PlotData& plot) {
  data_ = plot;
  rebuildSeries();
}

void PlotWidget::clearPoints() {
  for (auto& s : data_.series) {
    s.x.clear();
    s.y.clear();
  }
  for (auto* s : series_) s->clear();
  std::fill(shown_.begin(), shown_.end(), 0);
}

void PlotWidget::appendPoint(int series, double x, double y) {
  if (series < 0 || series >= static_cast<int>(data_.series.size())) return;
  data_.series[series].x.push_back(x);
  data_.series[series].y.push_back(y);
}

void PlotWidget::refresh() {
  // each curve is replaced as a whole: QLineSeries::append of a list redraws once per point in
  // Qt 6.4, which made long runs quadratic; long curves are thinned to about kMaxShown points
  constexpr std::size_t kMaxShown = 4000;
  for (std::size_t i = 0; i < series_.size(); ++i) {
    const PlotSeries& s = data_.series[i];
    if (s.x.size() == shown_[i]) continue;
    const std::size_t stride = s.x.size() > kMaxShown ? s.x.size() / kMaxShown + 1 : 1;
    QList<QPointF> points;
    points.reserve(static_cast<qsizetype>(s.x.size() / stride + 2));
    for (std::size_t k = 0; k < s.x.size(); k += stride) points.append(QPointF(s.x[k], s.y[k]));
    if (stride > 1) points.append(QPointF(s.x.back(), s.y.back()));
    series_[i]->replace(points);
    shown_[i] = s.x.size();
  }
  rescale();
}

void PlotWidget::rebuildSeries() {
  chart_->removeAllSeries();
  series_.clear();
  shown_.assign(data_.series.size(), 0);
  chart_->setTitle(QString::fromStdString(data_.title));
  xAxis_->setTitleText(QString::fromStdString(data_.xLabel));
  yAxis_->setTitleText(QString::fromStdString(data_.yLabel));
  legend_->clear();
  int widest = 0;
  for (const auto& s : data_.series) {
    auto* line = new QLineSeries;
    const QString name = QString::fromStdString(s.name);
    line->setName(name);
    line->setPen(seriesPen(series_.size(), 1.6));
    chart_->addSeries(line);
    line->attachAxis(xAxis_);
    line->attachAxis(yAxis_);
    series_.push_back(line);
    legend_->addItem(name);
    styleEntry(static_cast<int>(series_.size()) - 1);
    widest = std::max(widest, legend_->fontMetrics().horizontalAdvance(name));
  }
  legend_->setFixedWidth(std::min(widest + 60, 220));
  legend_->setVisible(!series_.empty());
  refresh();
}

void PlotWidget::styleEntry(int i) {
  QListWidgetItem* item = legend_->item(i);
  const bool shown = isSeriesVisible(i);
  QPixmap mark(28, 12);
  mark.fill(Qt::transparent);
  QPainter painter(&mark);
  painter.setRenderHint(QPainter::Antialiasing);
  QPen pen = seriesPen(static_cast<std::size_t>(i), 2.5);
  if (!shown) pen.setColor(QColor(200, 200, 200));
  painter.setPen(pen);
  painter.drawLine(QPointF(1, 6), QPointF(27, 6));
  painter.end();
  item->setIcon(QIcon(mark));
  item->setForeground(shown ? legend_->palette().color(QPalette::Text)
                            : legend_->palette().color(QPalette::Disabled, QPalette::Text));
  item->setToolTip(shown ? tr("%1: click to hide").arg(item->text())
                         : tr("%1 (hidden): click to show").arg(item->text()));
}

bool PlotWidget::isSeriesVisible(int i) const {
  return i >= 0 && i < static_cast<int>(series_.size()) && series_[i]->isVisible();
}

void PlotWidget::setSeriesVisible(int i, bool visible) {
  if (i < 0 || i >= static_cast<int>(series_.size())) return;
  series_[i]->setVisible(visible);
  styleEntry(i);
  rescale();
}

double PlotWidget::tickStep(Qt::Orientation axis) const {
  return (axis == Qt::Horizontal ? xAxis_ : yAxis_)->tickInterval();
}

void PlotWidget::updateTicks() {
  // on 1, 2 or 5 x 10^k, labelled without needless digits: up to 8 steps across (one per
  // 55 px of plot) and 6 up (one per 45 px), at least 4 either way
  const QRectF area = chart_->plotArea();
  const int across = area.width() > 1 ? std::clamp(static_cast<int>(area.width() / 55), 4, 8) : 8;
  const int up = area.height() > 1 ? std::clamp(static_cast<int>(area.height() / 45), 4, 6) : 6;
  for (QValueAxis* axis : {xAxis_, yAxis_}) {
    const double step = niceStep(axis->min(), axis->max(), axis == xAxis_ ? across : up);
    if (step <= 0) continue;
    if (axis->tickInterval() != step) axis->setTickInterval(step);
    const QString format = tickFormat(step, std::max(std::abs(axis->min()), std::abs(axis->max())));
    if (axis->labelFormat() != format) axis->setLabelFormat(format);
  }
}

void PlotWidget::rescale() {
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (std::size_t i = 0; i < data_.series.size(); ++i) {
    if (i < series_.size() && !series_[i]->isVisible()) continue;
    const PlotSeries& s = data_.series[i];
    for (std::size_t k = 0; k < s.x.size(); ++k) {
      if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k])) continue;
      x0 = std::min(x0, s.x[k]);
      x1 = std::max(x1, s.x[k]);
      y0 = std::min(y0, s.y[k]);
      y1 = std::max(y1, s.y[k]);
    }
  }
  if (!(x0 <= x1)) x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  if (x1 - x0 < 1e-12) x0 -= 0.5, x1 += 0.5;
  if (y1 - y0 < 1e-12) y0 -= 0.5, y1 += 0.5;
  if (data_.equalAspect) {
    // the same units per pixel on both axes, centred on the data, with 4 % room around it
    const double mx = 0.04 * (x1 - x0), my = 0.04 * (y1 - y0);
    x0 -= mx, x1 += mx, y0 -= my, y1 += my;
    const QRectF area = chart_->plotArea();
    lastArea_ = area;
    const double w = std::max(area.width(), 1.0), h = std::max(area.height(), 1.0);
    const double scale = std::max((x1 - x0) / w, (y1 - y0) / h);
    const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
    x0 = cx - 0.5 * scale * w, x1 = cx + 0.5 * scale * w;
    y0 = cy - 0.5 * scale * h, y1 = cy + 0.5 * scale * h;
  }
  if (!data_.equalAspect) {
    // a little room above and below, out to whole ticks
    const double my = 0.05 * (y1 - y0);
    y0 -= my, y1 += my;
    const double step = niceStep(y0, y1, 6);
    if (step > 0) y0 = std::floor(y0 / step + 1e-9) * step, y1 = std::ceil(y1 / step - 1e-9) * step;
  }
  rescaling_ = true;
  xAxis_->setRange(x0, x1);
  yAxis_->setRange(y0, y1);
  rescaling_ = false;
  updateTicks();
}

void PlotWidget::zoomBy(double factor) {
  chart_->zoom(factor);
}

void PlotWidget::resetZoom() {
  chart_->zoomReset();
  rescale();
}

void PlotWidget::exportPng(const QString& file) const {
  const QPixmap picture = const_cast<PlotWidget*>(this)->grab();
  if (picture.isNull() || !picture.save(file, "PNG"))
    throw std::runtime_error("cannot write the plot picture '" + file.toStdString() + "'");
}

QString PlotWidget::csvText() const {
  bool sharedX = !data_.series.empty();
  for (const auto& s : data_.series) sharedX = sharedX && s.x == data_.series.front().x;
  QString text;
  if (sharedX) {
    text += csvField(data_.xLabel.empty() ? "x" : data_.xLabel);
    for (const auto& s : data_.series) text += ',' + csvField(s.name);
    text += '\n';
    for (std::size_t k = 0; k < data_.series.front().x.size(); ++k) {
      text += numberText(data_.series.front().x[k]);
      for (const auto& s : data_.series) text += ',' + numberText(s.y[k]);
      text += '\n';
    }
    return text;
  }
  // curves on their own abscissae: one x/y column pair each
  std::size_t rows = 0;
  for (const auto& s : data_.series) {
    text += (text.isEmpty() ? "" : ",") + csvField(s.name + ".x") + ',' + csvField(s.name + ".y");
    rows = std::max(rows, s.x.size());
  }
  text += '\n';
  for (std::size_t k = 0; k < rows; ++k) {
    QStringList cells;
    for (const auto& s : data_.series) {
      cells << (k < s.x.size() ? numberText(s.x[k]) : QString());
      cells << (k < s.y.size() ? numberText(s.y[k]) : QString());
    }
    text += cells.join(',') + '\n';
  }
  return text;
}

void PlotWidget::exportCsv(const QString& file) const {
  QSaveFile out(file);
  const QByteArray bytes = csvText().toUtf8();
  if (!out.open(QIODevice::WriteOnly) || out.write(bytes) != bytes.size() || !out.commit())
    throw std::runtime_error("cannot write the plot data '" + file.toStdString() + "'");
}

}  // namespace bondsim::ui
