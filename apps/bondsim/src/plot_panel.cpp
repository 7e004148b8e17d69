#include "plot_panel.h"

#include <QFileDialog>
#include <QMessageBox>
#include <QToolBar>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <map>

#include "bondsim/ui/plot_widget.h"
#include "probe_feedback.h"
#include "variables_browser.h"

namespace bondsim::modeller {

using bondgraph::ElementKind;

PlotPanel::PlotPanel(QWidget* parent) : QTabWidget(parent), browser_(new VariablesBrowser) {
  setDocumentMode(true);
  connect(browser_, &VariablesBrowser::variableToggled, this,
          [this](int variable, bool shown) { choose(variable, shown); });
}

VariablesBrowser* PlotPanel::variablesBrowser() const {
  return browser_;
}

PlotPanel::~PlotPanel() {
  if (browser_ != nullptr && browser_->parent() == nullptr) delete browser_;
}

namespace {

// a plot with its own zoom and export tool bar
ui::PlotWidget* addPlotTab(QTabWidget* tabs, const QString& name) {
  auto* page = new QWidget;
  auto* layout = new QVBoxLayout(page);
  layout->setContentsMargins(0, 0, 0, 0);
  auto* bar = new QToolBar;
  auto* plot = new ui::PlotWidget;
  plot->setObjectName(name);
  bar->addAction(QObject::tr("Zoom in"), plot, [plot] { plot->zoomBy(1.5); });
  bar->addAction(QObject::tr("Zoom out"), plot, [plot] { plot->zoomBy(1 / 1.5); });
  bar->addAction(QObject::tr("Show all"), plot, [plot] { plot->resetZoom(); });
  bar->addAction(QObject::tr("Export picture..."), plot, [plot, name] {
    const QString file = QFileDialog::getSaveFileName(
        plot, QObject::tr("Export plot"), name + ".png",
        QObject::tr("PNG pictures (*.png);;SVG pictures (*.svg);;PDF documents (*.pdf)"));
    try {
      if (!file.isEmpty()) plot->exportPicture(file);
    } catch (const std::exception& e) {
      QMessageBox::warning(plot, QObject::tr("Export"), e.what());
    }
  });
  bar->addAction(QObject::tr("Export CSV..."), plot, [plot, name] {
    const QString file = QFileDialog::getSaveFileName(
        plot, QObject::tr("Export data"), name + ".csv", QObject::tr("CSV files (*.csv)"));
    try {
      if (!file.isEmpty()) plot->exportCsv(file);
    } catch (const std::exception& e) {
      QMessageBox::warning(plot, QObject::tr("Export"), e.what());
    }
  });
  layout->addWidget(bar);
  layout->addWidget(plot, 1);
  tabs->addTab(page, name);
  return plot;
}

}  // namespace

void PlotPanel::addMarker(double t, const QString& label) {
  for (ui::PlotWidget* plot : plots()) {
    if (!plot->data().equalAspect) plot->addMarker(t, label);
  }
}

std::string PlotPanel::setUp(const std::vector<DisplayInfo>& displays,
                             const std::vector<std::string>& channels,
                             const std::vector<std::string>& outputs,
                             const std::vector<OutputPair>& xy,
                             const std::vector<OutputPlace>& places) {
  while (count() > 0) {
    QWidget* w = widget(0);
    removeTab(0);
    delete w;
  }
  curves_.clear();
  named_.clear();
  chosenPlot_ = nullptr;
  feedback_ = nullptr;
  // the last run's variables and its checked ones: a run of the same model keeps the choice
  std::vector<std::string> before, beforeAll;
  for (int v : chosen_) before.push_back(variables_[v].name);
  for (const auto& v : variables_) beforeAll.push_back(v.name);
  variables_ = runVariables(displays, places, channels, outputs);
  times_.clear();
  columns_.assign(variables_.size(), {});
  chosen_.clear();
  int ownXY = -1;  // the tab of the model's first x-y display: the one shown first
  // channels are "<display>.<input>": group them by display
  std::vector<std::string> order;
  std::map<std::string, std::vector<int>> groups;
  for (std::size_t i = 0; i < channels.size(); ++i) {
    const std::string display = channelDisplay(channels[i]);
    if (!groups.count(display)) order.push_back(display);
    groups[display].push_back(static_cast<int>(i));
  }
  for (const auto& display : order) {
    const DisplayInfo* info = findDisplay(displays, display);
    const bool xy = info != nullptr && info->kind == ElementKind::XYPlot;
    ui::PlotWidget* plot = addPlotTab(this, QString::fromStdString(display));
    named_.emplace_back(QString::fromStdString(display), plot);
    ui::PlotData data;
    data.title = info != nullptr && !info->title.empty() ? info->title : display;
    const auto& ch = groups[display];
    if (xy && ch.size() >= 2) {
      if (ownXY < 0) ownXY = count() - 1;
      data.xLabel = channels[ch[0]];
      data.yLabel = channels[ch[1]];
      data.equalAspect = true;
      data.series.push_back({display, {}, {}});
      curves_.push_back({plot, 0, ch[0], ch[1], false});
    } else {
      data.xLabel = "time [s]";
      for (int c : ch) {
        curves_.push_back({plot, static_cast<int>(data.series.size()), -1, c, false});
        data.series.push_back({channels[c], {}, {}});
      }
    }
    plot->setData(data);
  }
  // the variables checked in the browser, every named output at first
  if (!variables_.empty()) {
    chosenPlot_ = addPlotTab(this, "outputs");
    named_.emplace_back("outputs", chosenPlot_);
    bool again = false;  // the same variables as the last run: keep its choice
    for (const auto& v : variables_)
      again = again || std::find(beforeAll.begin(), beforeAll.end(), v.name) != beforeAll.end();
    for (std::size_t i = 0; i < variables_.size(); ++i) {
      const bool was = std::find(before.begin(), before.end(), variables_[i].name) != before.end();
      if (again ? was : variables_[i].fromOutputs) chosen_.push_back(static_cast<int>(i));
    }
  }
  std::vector<bool> checked(variables_.size(), false);
  for (int v : chosen_) checked[v] = true;
  browser_->setVariables(variables_, checked);
  rebuildChosen();
  // pairs of named outputs, y over x, at equal scales
  std::string problem;
  const auto index = [&](const std::string& name) {
    const auto it = std::find(outputs.begin(), outputs.end(), name);
    if (it == outputs.end() && problem.empty())
      problem = "x-y plot of outputs: the model has no named output '" + name + "'";
    return it == outputs.end() ? -1 : static_cast<int>(it - outputs.begin());
  };
  ui::PlotData pairs;
  std::vector<Curve> pairCurves;
  for (const OutputPair& p : xy) {
    const int x = index(p.x), y = index(p.y);
    if (x < 0 || y < 0) continue;
    pairCurves.push_back({nullptr, static_cast<int>(pairs.series.size()), x, y, true});
    pairs.series.push_back({p.y + " over " + p.x, {}, {}});
    pairs.xLabel += (pairs.xLabel.empty() ? "" : ", ") + p.x;
    pairs.yLabel += (pairs.yLabel.empty() ? "" : ", ") + p.y;
  }
  if (!pairs.series.empty()) {
    ui::PlotWidget* plot = addPlotTab(this, "outputs x-y");
    named_.emplace_back("outputs x-y", plot);
    pairs.title = tr("Named outputs: ").toStdString();
    for (std::size_t i = 0; i < pairs.series.size(); ++i)
      pairs.title += (i > 0 ? ", " : "") + pairs.series[i].name;
    pairs.equalAspect = true;
    for (Curve& c : pairCurves) {
      c.plot = plot;
      curves_.push_back(c);
    }
    plot->setData(pairs);
  }
  if (ownXY >= 0) setCurrentIndex(ownXY);
  return problem;
}

void PlotPanel::choose(int variable, bool shown) {
  if (variable < 0 || variable >= static_cast<int>(variables_.size())) return;
  const auto at = std::lower_bound(chosen_.begin(), chosen_.end(), variable);
  const bool there = at != chosen_.end() && *at == variable;
  if (shown == there) return;
  if (shown)
    chosen_.insert(at, variable);
  else
    chosen_.erase(at);
  rebuildChosen();
}

void PlotPanel::rebuildChosen() {
  if (chosenPlot_ == nullptr) return;
  ui::PlotData data;
  data.title = tr("Variables").toStdString();
  data.xLabel = "time [s]";
  for (int v : chosen_) {
    const RunVariable& var = variables_[v];
    ui::PlotSeries s;
    s.name = var.name;
    s.x = times_;
    s.y = columns_[v];
    s.x.resize(s.y.size());
    s.unit = var.unit;
    s.quantity = var.quantity;
    s.colour = v;  // the same colour whenever it is shown
    data.series.push_back(std::move(s));
  }
  chosenPlot_->setData(data);
}

void PlotPanel::addRows(const std::vector<dae::OutputRow>& rows) {
  for (const auto& row : rows) {
    times_.push_back(row.time);
    for (std::size_t v = 0; v < variables_.size(); ++v) {
      const auto& values = variables_[v].fromOutputs ? row.outputs : row.channels;
      const auto column = static_cast<std::size_t>(variables_[v].column);
      columns_[v].push_back(column < values.size() ? values[column] : std::nan(""));
    }
    if (chosenPlot_ != nullptr)
      for (std::size_t i = 0; i < chosen_.size(); ++i)
        chosenPlot_->appendPoint(static_cast<int>(i), row.time, columns_[chosen_[i]].back());
    for (const auto& c : curves_) {
      const auto& values = c.fromOutputs ? row.outputs : row.channels;
      if (std::max(c.xChannel, c.yChannel) >= static_cast<int>(values.size())) continue;
      const double x = c.xChannel < 0 ? row.time : values[c.xChannel];
      c.plot->appendPoint(c.series, x, values[c.yChannel]);
    }
  }
}

void PlotPanel::addReplies(const std::vector<coupling::ProbeSource>& probes,
                           const std::vector<coupling::RowReply>& replies) {
  if (feedback_ == nullptr) {
    feedback_ = new ProbeFeedback(times_, columns_, variables_, probes);
    addTab(feedback_, tr("Probe feedback"));
  }
  feedback_->addReplies(replies);
}

void PlotPanel::refresh() {
  for (auto& [name, plot] : named_) plot->refresh();
  if (feedback_ != nullptr) feedback_->refresh();
}

ui::PlotWidget* PlotPanel::plot(const QString& name) const {
  for (const auto& [n, p] : named_)
    if (n == name) return p;
  if (feedback_ != nullptr && name == "Probe feedback") return feedback_->plot();
  return nullptr;
}

std::vector<ui::PlotWidget*> PlotPanel::plots() const {
  std::vector<ui::PlotWidget*> out;
  for (const auto& [n, p] : named_) out.push_back(p);
  return out;
}

}  // namespace bondsim::modeller
