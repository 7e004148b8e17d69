#pragma once

#include <QPointer>
#include <QTabWidget>
#include <string>
#include <vector>

#include "bondsim/coupling/reply_delay.h"
#include "bondsim/coupling/viewer_binding.h"
#include "bondsim/dae/simulation.h"
#include "display_info.h"
#include "output_pairs.h"
#include "run_variables.h"

namespace bondsim::ui {
class PlotWidget;
}

namespace bondsim::modeller {

class ModelDocument;
class ProbeFeedback;
class VariablesBrowser;

/// The plots of a run: one tab per display (an x-t plot draws each input against time, an x-y
/// plot its first input against its second, at equal scales), an "outputs" tab with the
/// variables checked in the variables browser over time (every named output at first; one y
/// axis per unit), and, when asked, an "outputs x-y" tab with pairs of named outputs at equal
/// scales (e.g. the path Yc over Xc with Yref over Xref). Each tab has zoom and PNG, SVG, PDF
/// and CSV export buttons. The model's own x-y display, when it has one, is the tab shown first.
class PlotPanel : public QTabWidget {
  Q_OBJECT

 public:
  /// An empty panel.
  explicit PlotPanel(QWidget* parent = nullptr);
  ~PlotPanel() override;
  /// Makes the plots for a run's channels and outputs (and the pairs of outputs in `xy`), and
  /// fills the variables browser (outputs placed by `places`). Returns why a pair was left out
  /// ("" when none was): it names an unknown output.
  std::string setUp(const std::vector<DisplayInfo>& displays,
                    const std::vector<std::string>& channels,
                    const std::vector<std::string>& outputs, const std::vector<OutputPair>& xy = {},
                    const std::vector<OutputPlace>& places = {});
  /// Adds rows to the plots (call refresh() to draw them).
  void addRows(const std::vector<dae::OutputRow>& rows);
  /// Connected runs: the replies held by the rows just added (one per row, in order); the
  /// first call adds the "Probe feedback" tab over the ipc outputs `probes`.
  void addReplies(const std::vector<coupling::ProbeSource>& probes,
                  const std::vector<coupling::RowReply>& replies);
  /// The "Probe feedback" tab of a connected run; nullptr before its first reply.
  ProbeFeedback* probeFeedback() const { return feedback_; }
  /// Marks time `t` [s] with `label` (e.g. a live parameter change "U = 5") on every plot over
  /// time; setUp (a new run) removes the marks.
  void addMarker(double t, const QString& label);
  /// Draws the points added since the last refresh.
  void refresh();
  /// The plot of a display (by hierarchical or channel prefix), "outputs" or "Probe feedback";
  /// nullptr if none.
  ui::PlotWidget* plot(const QString& name) const;
  /// Every plot, in tab order.
  std::vector<ui::PlotWidget*> plots() const;
  /// The variables browser (the window docks it; without a parent the panel deletes it).
  VariablesBrowser* variablesBrowser() const;
  /// The run's variables, in the browser's order.
  const std::vector<RunVariable>& variables() const { return variables_; }

 private:
  void choose(int variable, bool shown);
  void rebuildChosen();

  struct Curve {
    ui::PlotWidget* plot;
    int series;
    int xChannel;  ///< -1 = time; else like yChannel
    int yChannel;  ///< index into channels, or into outputs when fromOutputs
    bool fromOutputs;
  };
  std::vector<Curve> curves_;
  std::vector<std::pair<QString, ui::PlotWidget*>> named_;
  QPointer<VariablesBrowser> browser_;
  std::vector<RunVariable> variables_;
  std::vector<double> times_;                 ///< every row's time, s
  std::vector<std::vector<double>> columns_;  ///< every row's value of each variable
  std::vector<int> chosen_;                   ///< the variables in the "outputs" plot, in order
  ui::PlotWidget* chosenPlot_ = nullptr;      ///< the "outputs" plot
  ProbeFeedback* feedback_ = nullptr;         ///< the "Probe feedback" tab, when connected
};

}  // namespace bondsim::modeller
