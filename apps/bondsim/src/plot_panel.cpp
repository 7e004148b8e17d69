#include "plot_panel.h"

#include <QFileDialog>
#include <QMessageBox>
#include <QToolBar>
#include <QVBoxLayout>
#include <algorithm>
#include <functional>
#include <map>

#include "bondsim/ui/plot_widget.h"
#include "model_document.h"

namespace bondsim::modeller {

using bondgraph::ElementKind;

std::vector<DisplayInfo> collectDisplays(const ModelDocument& doc) {
  std::vector<DisplayInfo> out;
  std::function<void(const DocumentPath&, int)> walk = [&](const DocumentPath& path, int depth) {
    const bondgraph::Document* d = doc.document(path);
    if (d == nullptr || depth > 64) return;
    for (const auto& c : d->components) {
      DocumentPath p = path;
      p.push_back(c.name);
      if (c.kind == ElementKind::XTPlot || c.kind == ElementKind::XYPlot) {
        const std::string* title = c.property("title");
        out.push_back({pathText(p), c.kind, title != nullptr ? *title : std::string()});
      }
      if (c.kind == ElementKind::Word) walk(p, depth + 1);
    }
  };
  walk({}, 0);
  return out;
}

PlotPanel::PlotPanel(QWidget* parent) : QTabWidget(parent) {
  setDocumentMode(true);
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
  bar->addAction(QObject::tr("Export PNG..."), plot, [plot, name] {
    const QString file = QFileDialog::getSaveFileName(
        plot, QObject::tr("Export plot"), name + ".png", QObject::tr("PNG pictures (*.png)"));
    try {
      if (!file.isEmpty()) plot->exportPng(file);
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

std::string PlotPanel::setUp(const std::vector<DisplayInfo>& displays,
                             const std::vector<std::string>& channels,
                             const std::vector<std::string>& outputs,
                             const std::vector<OutputPair>& xy) {
  while (count() > 0) {
    QWidget* w = widget(0);
    removeTab(0);
    delete w;
  }
  curves_.clear();
  named_.clear();
  int ownXY = -1;  // the tab of the model's first x-y display: the one shown first
  // channels are "<display>.<input>": group them by display
  std::vector<std::string> order;
  std::map<std::string, std::vector<int>> groups;
  for (std::size_t i = 0; i < channels.size(); ++i) {
    const auto dot = channels[i].rfind('.');
    const std::string display = dot == std::string::npos ? channels[i] : channels[i].substr(0, dot);
    if (!groups.count(display)) order.push_back(display);
    groups[display].push_back(static_cast<int>(i));
  }
  for (const auto& display : order) {
    const DisplayInfo* info = nullptr;
    for (const auto& d : displays) {
      const bool tail =
          d.path.size() > display.size() &&
          d.path.compare(d.path.size() - display.size(), display.size(), display) == 0 &&
          d.path[d.path.size() - display.size() - 1] == '.';
      if (d.path == display || (info == nullptr && tail)) info = &d;
    }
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
  if (!outputs.empty()) {
    ui::PlotWidget* plot = addPlotTab(this, "outputs");
    named_.emplace_back("outputs", plot);
    ui::PlotData data;
    data.title = tr("Named outputs").toStdString();
    data.xLabel = "time [s]";
    for (std::size_t i = 0; i < outputs.size(); ++i) {
      curves_.push_back({plot, static_cast<int>(i), -1, static_cast<int>(i), true});
      data.series.push_back({outputs[i], {}, {}});
    }
    plot->setData(data);
  }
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

void PlotPanel::addRows(const std::vector<dae::OutputRow>& rows) {
  for (const auto& row : rows) {
    for (const auto& c : curves_) {
      const auto& values = c.fromOutputs ? row.outputs : row.channels;
      if (std::max(c.xChannel, c.yChannel) >= static_cast<int>(values.size())) continue;
      const double x = c.xChannel < 0 ? row.time : values[c.xChannel];
      c.plot->appendPoint(c.series, x, values[c.yChannel]);
    }
  }
}

void PlotPanel::refresh() {
  for (auto& [name, plot] : named_) plot->refresh();
}

ui::PlotWidget* PlotPanel::plot(const QString& name) const {
  for (const auto& [n, p] : named_)
    if (n == name) return p;
  return nullptr;
}

std::vector<ui::PlotWidget*> PlotPanel::plots() const {
  std::vector<ui::PlotWidget*> out;
  for (const auto& [n, p] : named_) out.push_back(p);
  return out;
}

}  // namespace bondsim::modeller
