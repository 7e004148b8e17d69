#pragma once

#include <QTabWidget>
#include <string>
#include <vector>

#include "bondsim/bondgraph/element_kind.h"
#include "bondsim/dae/simulation.h"
#include "output_pairs.h"

namespace bondsim::ui {
class PlotWidget;
}

namespace bondsim::modeller {

class ModelDocument;

/// A display block of a model (x-t or x-y plot) with its hierarchical name and title.
struct DisplayInfo {
  std::string path;             ///< hierarchical name, e.g. "Osc.Plot"
  bondgraph::ElementKind kind;  ///< XTPlot or XYPlot
  std::string title;            ///< its title property ("" when none)
};

/// Every x-t and x-y display of the model, library components included.
std::vector<DisplayInfo> collectDisplays(const ModelDocument& doc);

/// The plots of a run: one tab per display (an x-t plot draws each input against time, an x-y
/// plot its first input against its second, at equal scales), one for the named outputs over
/// time, and, when asked, an "outputs x-y" tab with pairs of named outputs at equal scales (e.g.
/// the path Yc over Xc with Yref over Xref). Each tab has zoom and PNG / CSV export buttons.
class PlotPanel : public QTabWidget {
  Q_OBJECT

 public:
  /// An empty panel.
  explicit PlotPanel(QWidget* parent = nullptr);
  /// Makes the plots for a run's channels and outputs (and the pairs of outputs in `xy`).
  /// Returns why a pair was left out ("" when none was): it names an unknown output.
  std::string setUp(const std::vector<DisplayInfo>& displays,
                    const std::vector<std::string>& channels,
                    const std::vector<std::string>& outputs,
                    const std::vector<OutputPair>& xy = {});
  /// Adds rows to the plots (call refresh() to draw them).
  void addRows(const std::vector<dae::OutputRow>& rows);
  /// Draws the points added since the last refresh.
  void refresh();
  /// The plot of a display (by hierarchical or channel prefix) or "outputs"; nullptr if none.
  ui::PlotWidget* plot(const QString& name) const;
  /// Every plot, in tab order.
  std::vector<ui::PlotWidget*> plots() const;

 private:
  struct Curve {
    ui::PlotWidget* plot;
    int series;
    int xChannel;  ///< -1 = time; else like yChannel
    int yChannel;  ///< index into channels, or into outputs when fromOutputs
    bool fromOutputs;
  };
  std::vector<Curve> curves_;
  std::vector<std::pair<QString, ui::PlotWidget*>> named_;
};

}  // namespace bondsim::modeller
