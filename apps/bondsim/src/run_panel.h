#pragma once

#include <QWidget>

#include <string>
#include <vector>

#include "bondsim/dae/compiled_model.h"
#include "bondsim/dae/parameter_changes.h"
#include "bondsim/dae/solver_options.h"
#include "power_flow.h"
#include "run_dialog.h"

class QLabel;
class QProgressBar;
class QPushButton;
class QTimer;

namespace bondsim::modeller {

class ModelDocument;
class PlotPanel;
class SimulationWorker;

/// Runs a model in a worker thread: a progress bar (model time / end time), Stop, the viewer
/// link's state when the run is connected to bondsim3d, and the solver statistics at the end;
/// the plots are fed at the chosen frame rate while it runs.
class RunPanel : public QWidget {
  Q_OBJECT

 public:
  /// A panel that feeds `plots`.
  explicit RunPanel(PlotPanel* plots, QWidget* parent = nullptr);
  ~RunPanel() override;
  /// Starts a run of `doc`'s model with `choice`; false when one is running.
  bool start(const ModelDocument& doc, const RunChoice& choice);
  /// The live parameters of the runs started from now on (CompileOptions::liveParameters).
  void setLiveParameters(std::vector<std::string> names) { live_ = std::move(names); }
  /// The live parameters of the run going on (or the last one).
  const std::vector<std::string>& runLiveParameters() const { return runLive_; }
  /// Live parameter `name` of the run going on takes `value` at its next output time; the
  /// plots mark it. False when no run goes on.
  bool changeParameter(const QString& name, double value);
  /// Schedules a live parameter change at change.time [s] (-inf: the next output time) of the
  /// run going on, or, before a run, of the next run (from its first output time on).
  void scheduleChange(dae::ParameterChange change);
  /// The parameters of the model the last run built (empty before one).
  const std::vector<dae::ParameterValue>& parameters() const { return parameters_; }
  /// Asks the run to stop.
  void stop();
  /// True while a run goes on.
  bool isRunning() const { return worker_ != nullptr; }
  /// The progress bar (0-1000 of the end time).
  QProgressBar* progressBar() const { return progress_; }
  /// The statistics or error text of the last run.
  QString summary() const;
  /// The viewer link's state ("" for a run without the viewer).
  QString linkState() const;
  /// The mean |power| of every bond over the last finished run (empty before one).
  const PowerFlow& powerFlow() const { return powerFlow_; }
  /// The document the power flow belongs to (compared, never followed; nullptr when none). An
  /// edit of it takes the power flow away.
  const ModelDocument* powerFlowSource() const { return powerFlow_.empty() ? nullptr : source_; }

 Q_SIGNALS:
  /// The run ended; `ok` is false when it failed.
  void finished(bool ok);
  /// Live parameter `name` took `value` [its units] at output time `time` [s] of the run.
  void parameterChanged(const QString& name, double value, double time);
  /// The run's model compiled: parameters() holds its parameters.
  void modelBuilt();
  /// The viewer link changed (connecting, connected, lost, closed).
  void linkStateChanged(const QString& text);

 private:
  void drain();

  PlotPanel* plots_;
  QProgressBar* progress_;
  QPushButton* stop_;
  QLabel* link_;
  QLabel* summary_;
  QTimer* timer_;
  SimulationWorker* worker_ = nullptr;
  bool plotsReady_ = false;
  QString plotProblem_;  ///< why an outputs x-y pair was left out, "" when none was
  PowerFlow powerFlow_;  ///< of the last finished run
  std::vector<std::string> live_, runLive_;      ///< for the next run, of the run going on
  std::vector<dae::ParameterChange> pending_;    ///< scheduled for the next run
  std::vector<dae::ParameterValue> parameters_;  ///< of the model the last run built
  const ModelDocument* source_ = nullptr;        ///< what the last run ran
  QMetaObject::Connection sourceChanged_;        ///< its edits clear powerFlow_
};

}  // namespace bondsim::modeller
