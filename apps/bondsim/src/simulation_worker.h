#pragma once

#include <QString>
#include <QThread>
#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "bondsim/bondgraph/model.h"
#include "bondsim/coupling/viewer_coupling.h"
#include "bondsim/dae/energy_balance.h"
#include "bondsim/dae/parameter_changes.h"
#include "bondsim/dae/simulation.h"
#include "bondsim/ipc/pacing_stats.h"
#include "power_flow.h"

namespace bondsim::modeller {

/// Builds and runs a copy of a model in its own thread, optionally connected to a bondsim3d
/// viewer (bondsim::coupling, as `bondsim-cli run --connect` does). Output rows collect in a
/// buffer that the GUI drains at screen rate (takeRows); stop() ends the run at the next output
/// row and, when connected, closes the link with a bye.
class SimulationWorker : public QThread {
  Q_OBJECT

 public:
  /// A worker for `model` (copied) with `options`; with `viewer` set it runs connected.
  SimulationWorker(const bondgraph::Model& model, dae::SolverOptions options,
                   std::optional<coupling::CouplingOptions> viewer = std::nullopt,
                   QObject* parent = nullptr);
  /// The live parameters of the run (CompileOptions::liveParameters); call before start().
  void setLiveParameters(std::vector<std::string> names) { live_ = std::move(names); }
  /// Live parameter change.name takes change.value at the first output row at or after
  /// change.time [s] (-inf: the next one; thread-safe): the solver restarts there
  /// (dae::ParameterSchedule, as `bondsim-cli run --change`).
  void changeParameter(dae::ParameterChange change);
  /// The changes applied since the last call, with their times.
  std::vector<dae::AppliedChange> takeChanges();
  /// Every change applied in the run (valid after finished).
  std::vector<dae::AppliedChange> appliedChanges() const;
  /// Asks the run to stop at the next output row.
  void stop() { stopRequested_ = true; }
  /// The rows produced since the last call (on the output grid only, also when connected);
  /// with `replies`, a connected run also gives the viewer reply each of them held.
  std::vector<dae::OutputRow> takeRows(std::vector<coupling::RowReply>* replies = nullptr);
  /// A connected run's ipc outputs (valid once connected; empty otherwise).
  std::vector<coupling::ProbeSource> probeSources() const;
  /// Channel names (valid once built()).
  std::vector<std::string> channelNames() const;
  /// Named outputs, then "live.NAME" per live parameter (valid once built()).
  std::vector<std::string> outputNames() const;
  /// The model's parameters with their values (valid once built()).
  std::vector<dae::ParameterValue> parameters() const {
    std::lock_guard lock(mutex_);
    return info_.parameters;
  }
  /// True once the model compiled.
  bool built() const { return built_; }
  /// The result (valid after finished when error() is empty).
  const dae::SimulationResult& result() const { return result_; }
  /// The failure text, "" when the run succeeded.
  const std::string& error() const { return error_; }
  /// The statistics as readable lines (with the viewer's frame counts when connected).
  std::string statisticsText() const;
  /// The options of the run.
  const dae::SolverOptions& options() const { return options_; }
  /// The frame counts of a connected run (valid after finished).
  const std::optional<ipc::PacingStats>& viewerStats() const { return viewerStats_; }
  /// The energy balance at the last row (valid after finished; nullopt before any row).
  std::optional<dae::EnergyBalance> energyBalance() const;
  /// The power flow of the run (valid after finished; empty before any row).
  PowerFlow powerFlow() const;

 Q_SIGNALS:
  /// The model compiled; channel and output names are known.
  void modelBuilt();
  /// The viewer link changed: "Connecting to ...", "Connected to viewer ...", "Viewer lost:
  /// ...", and at the end the frame counts. Emitted from the worker thread.
  void linkStateChanged(const QString& text);

 protected:
  /// Compiles and simulates.
  void run() override;

 private:
  bool push(const dae::OutputRow& row, const dae::ModelDae& system,
            const coupling::RowReply* reply = nullptr);
  void applyChanges(double t, dae::ModelDae& system);

  bondgraph::Model model_;
  dae::SolverOptions options_;
  std::optional<coupling::CouplingOptions> viewer_;
  std::vector<std::string> live_;
  dae::ParameterSchedule schedule_;          ///< changes asked for (under mutex_)
  std::vector<dae::AppliedChange> applied_;  ///< every change applied
  std::size_t changesTaken_ = 0;             ///< of applied_, handed to takeChanges
  std::atomic<bool> stopRequested_{false};
  std::atomic<bool> built_{false};
  mutable std::mutex mutex_;
  std::vector<dae::OutputRow> rows_;
  std::vector<coupling::RowReply> replies_;    ///< connected: the reply each row held
  std::vector<coupling::ProbeSource> probes_;  ///< connected: the ipc outputs
  long outputRows_ = 0;  ///< rows on the output grid (a connected run's solver grid is finer)
  std::vector<std::string> channels_, outputs_;
  dae::SimulationResult result_;
  std::string error_;
  std::optional<ipc::PacingStats> viewerStats_;
  dae::ModelInfo info_;                      ///< of the compiled model: energy columns, causality
  std::vector<double> lastEnergy_;           ///< the energy columns of the last row
  double startTime_ = 0.0, lastTime_ = 0.0;  ///< of the first and the last row [s]
};

}  // namespace bondsim::modeller
