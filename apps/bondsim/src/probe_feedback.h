#pragma once

#include <QWidget>
#include <string>
#include <vector>

#include "bondsim/coupling/reply_delay.h"
#include "bondsim/coupling/viewer_binding.h"
#include "run_variables.h"

class QComboBox;
class QLabel;

namespace bondsim::ui {
class PlotWidget;
}

namespace bondsim::modeller {

/// The "Probe feedback" tab of a connected run: a value the viewer returned (an ipc output,
/// e.g. Pipe.cx, the probe coordinate Robotino/center.x) and a variable of the model's own
/// (e.g. Xc) on one time axis, with the delay of the replies in frames (mean and max, measured
/// from their time stamps: (row time − reply time) · fps).
class ProbeFeedback : public QWidget {
  Q_OBJECT

 public:
  /// A tab over the run's `variables` with their values per row (`times` in s, `columns` per
  /// variable: the plot panel's, which must outlive it) and the ipc outputs `probes`. The first
  /// probe coordinate is paired with the first named output whose name starts with its axis
  /// letter (Xc for an x), else with the first variable.
  ProbeFeedback(const std::vector<double>& times, const std::vector<std::vector<double>>& columns,
                const std::vector<RunVariable>& variables,
                std::vector<coupling::ProbeSource> probes, QWidget* parent = nullptr);
  /// Adds the replies held by the rows the panel added last (one per row, in order).
  void addReplies(const std::vector<coupling::RowReply>& replies);
  /// Pushes the new points to the plot and updates the delay read-out.
  void refresh();
  /// Chooses the pair by name: an ipc output (e.g. "Pipe.cx") and a run variable (e.g. "Xc");
  /// false, and nothing changed, when either is unknown.
  bool setPair(const std::string& probe, const std::string& variable);
  /// The plot: curve 0 the viewer's value, curve 1 the model's, over time [s].
  ui::PlotWidget* plot() const { return plot_; }
  /// The delay read-out, e.g. "Reply delay: mean 1 frame, max 1 frame (200 rows)".
  QString delayText() const;
  /// The delays so far, in frames, of the rows that held a reply.
  const coupling::ReplyDelayStats& delays() const { return stats_; }

 private:
  void rebuild();

  const std::vector<double>& times_;
  const std::vector<std::vector<double>>& columns_;
  const std::vector<RunVariable>& variables_;
  std::vector<coupling::ProbeSource> probes_;
  std::vector<std::vector<double>> held_;  ///< per probe, per row: the held value (NaN: none)
  coupling::ReplyDelayStats stats_;
  QComboBox* probeBox_;
  QComboBox* modelBox_;
  QLabel* delayLabel_;
  ui::PlotWidget* plot_;
  std::size_t plotted_ = 0;  ///< rows already appended to the plot
};

}  // namespace bondsim::modeller
