#include "bondsim/ui/plot_widget.h"

#include <QBoxLayout>
#include <QChart>
#include <QChartView>
#include <QFile>
#include <QFileInfo>
#include <QLineSeries>
#include <QListWidget>
#include <QPainter>
#include <QPixmap>
#include <QResizeEvent>
#include <QSaveFile>
#include <QValueAxis>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "bondsim/ui/plot_axes.h"
#include "bondsim/ui/plot_csv.h"
#include "bondsim/ui/plot_ranges.h"
#include "bondsim/ui/plot_readout.h"
#include "bondsim/ui/plot_style.h"
#include "bondsim/ui/widget_export.h"
#include "plot_hover.h"
#include "plot_legend.h"
#include "plot_markers.h"

namespace bondsim::ui {

namespace {

// `a` moved towards `b` by `t` (0-1)
QColor mix(const QColor& a, const QColor& b, double t) {
  return QColor::fromRgbF(static_cast<float>(a.redF() + t * (b.redF() - a.redF())),
                          static_cast<float>(a.greenF() + t * (b.greenF() - a.greenF())),
                          static_cast<float>(a.blueF() + t * (b.blueF() - a.blueF())));
}

}  // namespace

PlotWidget::PlotWidget(QWidget* parent)
    : QWidget(parent),
      chart_(new QChart),
      view_(new QChartView(chart_)),
      xAxis_(new QValueAxis),
      legend_(new PlotLegend),
      hover_(nullptr) {
  chart_->addAxis(xAxis_, Qt::AlignBottom);
  xAxis_->setTickType(QValueAxis::TicksDynamic);
  xAxis_->setTickAnchor(0.0);
  markers_ = std::make_unique<PlotMarkers>(chart_, xAxis_);
  connect(xAxis_, &QValueAxis::rangeChanged, this, [this] {
    updateTicks();
    markers_->layout();
  });
  // our own legend lists every curve, however many, and toggles them
  chart_->legend()->hide();
  view_->setRubberBand(QChartView::RectangleRubberBand);
  view_->setRenderHint(QPainter::Antialiasing);
  connect(legend_, &PlotLegend::entryClicked, this,
          [this](int i) { setSeriesVisible(i, !isSeriesVisible(i)); });
  // the read-out: the x under the cursor, from the x axis's range over the plot area
  hover_ = new PlotHover(view_, [this](QPointF at) {
    const QRectF area = chart_->plotArea();
    const double x = xAxis_->min() + (at.x() - area.left()) / std::max(area.width(), 1.0) *
                                         (xAxis_->max() - xAxis_->min());
    std::vector<bool> shown;
    for (std::size_t i = 0; i < series_.size(); ++i) shown.push_back(series_[i]->isVisible());
    if (data_.equalAspect) {
      // a path: x and y of the cursor (time is not an axis here)
      const double y = yAxes_.front()->max() - (at.y() - area.top()) /
                                                   std::max(area.height(), 1.0) *
                                                   (yAxes_.front()->max() - yAxes_.front()->min());
      return QString("%1 = %2\n%3 = %4")
          .arg(QString::fromStdString(data_.xLabel.empty() ? "x" : data_.xLabel))
          .arg(x, 0, 'g', 4)
          .arg(QString::fromStdString(data_.yLabel.empty() ? "y" : data_.yLabel))
          .arg(y, 0, 'g', 4);
    }
    return readoutText(data_, shown, x);
  });
  auto* layout = new QBoxLayout(QBoxLayout::LeftToRight, this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  layout->addWidget(view_, 1);
  layout->addWidget(legend_);
  // equal scales depend on the plot area's shape: follow it
  connect(chart_, &QChart::plotAreaChanged, this, [this](const QRectF& area) {
    updateTicks();
    markers_->layout();
    if (!data_.equalAspect || rescaling_ ||
        std::abs(area.width() - lastArea_.width()) + std::abs(area.height() - lastArea_.height()) <
            2)
      return;
    rescale();
  });
  rebuildSeries();
  applyPalette();
}

PlotWidget::~PlotWidget() = default;

void PlotWidget::addMarker(double x, const QString& label) {
  markers_->add({x, label});
}

void PlotWidget::clearMarkers() {
  markers_->clear();
}

const std::vector<PlotMarker>& PlotWidget::markers() const {
  return markers_->markers();
}

void PlotWidget::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  placeLegend();
}

void PlotWidget::placeLegend() {
  // beside the chart when there is room, else under it with the entries flowing in rows
  const bool below = width() < kNarrowWidth;
  if (below == legendBelow_) return;
  legendBelow_ = below;
  static_cast<QBoxLayout*>(layout())->setDirection(below ? QBoxLayout::TopToBottom
                                                         : QBoxLayout::LeftToRight);
  legend_->setBelow(below);
}

QListWidget* PlotWidget::legend() const {
  return legend_;
}

bool PlotWidget::isLegendBelow() const {
  return legendBelow_;
}

void PlotWidget::changeEvent(QEvent* event) {
  QWidget::changeEvent(event);
  if (event->type() == QEvent::PaletteChange) applyPalette();
}

void PlotWidget::applyPalette() {
  // Qt Charts draws in its own light theme: take the widget's palette instead
  const QPalette& p = palette();
  const QColor base = p.color(QPalette::Base), text = p.color(QPalette::Text);
  chart_->setBackgroundBrush(base);
  chart_->setPlotAreaBackgroundVisible(false);
  chart_->setTitleBrush(text);
  view_->setBackgroundBrush(base);
  std::vector<QValueAxis*> axes = yAxes_;
  axes.push_back(xAxis_);
  for (QValueAxis* axis : axes) {
    axis->setLabelsBrush(text);
    axis->setTitleBrush(text);
    axis->setLinePenColor(mix(base, text, 0.5));
    axis->setGridLineColor(mix(base, text, 0.15));
  }
  legend_->setPalette(p);
  hover_->applyPalette();
  markers_->applyPalette(palette());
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
  // one y axis per unit, left, right, left...; the axes there are kept
  const AxisGroups groups = groupByUnit(data_);
  axisOf_ = groups.axisOf;
  while (yAxes_.size() > groups.units.size()) {
    chart_->removeAxis(yAxes_.back());
    delete yAxes_.back();
    yAxes_.pop_back();
  }
  while (yAxes_.size() < groups.units.size()) {
    auto* axis = new QValueAxis;
    axis->setTickType(QValueAxis::TicksDynamic);
    axis->setTickAnchor(0.0);
    chart_->addAxis(axis, yAxes_.size() % 2 == 0 ? Qt::AlignLeft : Qt::AlignRight);
    connect(axis, &QValueAxis::rangeChanged, this, [this] { updateTicks(); });
    yAxes_.push_back(axis);
  }
  // several axes side by side: smaller titles, so that their tick labels keep their room
  QFont titleFont = font();
  titleFont.setBold(true);
  if (yAxes_.size() > 1) titleFont.setPointSizeF(titleFont.pointSizeF() * 0.85);
  for (std::size_t a = 0; a < yAxes_.size(); ++a) {
    yAxes_[a]->setTitleText(QString::fromStdString(axisTitle(data_, groups, static_cast<int>(a))));
    yAxes_[a]->setTitleFont(titleFont);
  }
  QStringList names;
  std::vector<std::size_t> pens;
  for (std::size_t i = 0; i < data_.series.size(); ++i) {
    const PlotSeries& s = data_.series[i];
    auto* line = new QLineSeries;
    const QString name = QString::fromStdString(s.name);
    line->setName(name);
    line->setPen(
        seriesPen(pens.emplace_back(s.colour >= 0 ? static_cast<std::size_t>(s.colour) : i), 1.6));
    chart_->addSeries(line);
    line->attachAxis(xAxis_);
    line->attachAxis(yAxes_[axisOf_[i]]);
    series_.push_back(line);
    names << (s.unit.empty() ? name : name + " [" + QString::fromStdString(s.unit) + "]");
  }
  legend_->setEntries(names, pens);
  legend_->setVisible(!series_.empty());
  if (hover_ != nullptr) applyPalette();
  refresh();
}

bool PlotWidget::isSeriesVisible(int i) const {
  return i >= 0 && i < static_cast<int>(series_.size()) && series_[i]->isVisible();
}

void PlotWidget::setSeriesVisible(int i, bool visible) {
  if (i < 0 || i >= static_cast<int>(series_.size())) return;
  series_[i]->setVisible(visible);
  legend_->setShown(i, visible);
  rescale();
}

double PlotWidget::tickStep(Qt::Orientation axis) const {
  return (axis == Qt::Horizontal ? xAxis_ : yAxes_.front())->tickInterval();
}

int PlotWidget::axisOfSeries(int series) const {
  return series >= 0 && series < static_cast<int>(axisOf_.size()) ? axisOf_[series] : -1;
}

QString PlotWidget::hoverAt(QPoint pos) {
  hover_->showAt(pos);
  return hover_->text();
}

QString PlotWidget::hoverText() const {
  return hover_->text();
}

bool PlotWidget::isCrosshairShown() const {
  return hover_->isShown();
}

void PlotWidget::updateTicks() {
  // on 1, 2 or 5 x 10^k, labelled without needless digits: up to 8 steps across (one per
  // 55 px of plot) and 6 up (one per 45 px), at least 4 either way
  const QRectF area = chart_->plotArea();
  const int across = area.width() > 1 ? std::clamp(static_cast<int>(area.width() / 55), 4, 8) : 8;
  const int up = area.height() > 1 ? std::clamp(static_cast<int>(area.height() / 45), 4, 6) : 6;
  std::vector<QValueAxis*> axes = yAxes_;
  axes.push_back(xAxis_);
  for (QValueAxis* axis : axes) {
    const double step = niceStep(axis->min(), axis->max(), axis == xAxis_ ? across : up);
    if (step <= 0) continue;
    if (axis->tickInterval() != step) axis->setTickInterval(step);
    const QString format = tickFormat(step, std::max(std::abs(axis->min()), std::abs(axis->max())));
    if (axis->labelFormat() != format) axis->setLabelFormat(format);
  }
}

void PlotWidget::rescale() {
  std::vector<bool> shown;
  for (QLineSeries* line : series_) shown.push_back(line->isVisible());
  const QRectF area = chart_->plotArea();
  if (data_.equalAspect) lastArea_ = area;
  const PlotRanges ranges =
      plotRanges(data_, shown, axisOf_, yAxes_.size(), area.width(), area.height());
  rescaling_ = true;
  xAxis_->setRange(ranges.x.first, ranges.x.second);
  for (std::size_t a = 0; a < yAxes_.size() && a < ranges.y.size(); ++a)
    yAxes_[a]->setRange(ranges.y[a].first, ranges.y[a].second);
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

void PlotWidget::exportPicture(const QString& file) {
  const QString suffix = QFileInfo(file).suffix().toLower();
  if (suffix == "png")
    exportPng(file);
  else if (suffix == "svg")
    exportSvg(file);
  else if (suffix == "pdf")
    exportPdf(file);
  else
    throw std::runtime_error("'" + file.toStdString() +
                             "': a plot is exported as .png, .svg or .pdf");
}

void PlotWidget::exportSvg(const QString& file) {
  hover_->hide();
  writeWidgetSvg(*this, file, QString::fromStdString(data_.title));
}

void PlotWidget::exportPdf(const QString& file) {
  hover_->hide();
  writeWidgetPdf(*this, file, QString::fromStdString(data_.title));
}

void PlotWidget::exportPng(const QString& file) const {
  hover_->hide();
  const QPixmap picture = const_cast<PlotWidget*>(this)->grab();
  if (picture.isNull() || !picture.save(file, "PNG"))
    throw std::runtime_error("cannot write the plot picture '" + file.toStdString() + "'");
}

QString PlotWidget::csvText() const {
  return plotCsv(data_);
}

void PlotWidget::exportCsv(const QString& file) const {
  QSaveFile out(file);
  const QByteArray bytes = csvText().toUtf8();
  if (!out.open(QIODevice::WriteOnly) || out.write(bytes) != bytes.size() || !out.commit())
    throw std::runtime_error("cannot write the plot data '" + file.toStdString() + "'");
}

}  // namespace bondsim::ui
