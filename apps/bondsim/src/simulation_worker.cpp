#include "simulation_worker.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "bondsim/coupling/frame_grid.h"
#include "bondsim/dae/model_dae.h"
#include "bondsim/dae/nonfinite_check.h"
#include "bondsim/dae/solver_error.h"
#include "bondsim/ipc/channel_name.h"
#include "bondsim/ipc/link_error.h"
#include "edit_command.h"
#include "model_build.h"
#include "viewer_messages.h"

namespace bondsim::modeller {

SimulationWorker::SimulationWorker(const bondgraph::Model& model, dae::SolverOptions options,
                                   std::optional<coupling::CouplingOptions> viewer, QObject* parent)
    : QThread(parent),
      model_(cloneModel(model)),
      options_(std::move(options)),
      viewer_(std::move(viewer)) {}

std::vector<dae::OutputRow> SimulationWorker::takeRows(std::vector<coupling::RowReply>* replies) {
  std::lock_guard lock(mutex_);
  std::vector<dae::OutputRow> rows;
  rows.swap(rows_);
  if (replies != nullptr) replies->swap(replies_);
  replies_.clear();
  return rows;
}

std::vector<coupling::ProbeSource> SimulationWorker::probeSources() const {
  std::lock_guard lock(mutex_);
  return probes_;
}

std::vector<std::string> SimulationWorker::channelNames() const {
  std::lock_guard lock(mutex_);
  return channels_;
}

std::vector<std::string> SimulationWorker::outputNames() const {
  std::lock_guard lock(mutex_);
  return outputs_;
}

void SimulationWorker::changeParameter(dae::ParameterChange change) {
  std::lock_guard lock(mutex_);
  schedule_.add(std::move(change));
}

std::vector<dae::AppliedChange> SimulationWorker::takeChanges() {
  std::lock_guard lock(mutex_);
  std::vector<dae::AppliedChange> out(applied_.begin() + static_cast<long>(changesTaken_),
                                      applied_.end());
  changesTaken_ = applied_.size();
  return out;
}

std::vector<dae::AppliedChange> SimulationWorker::appliedChanges() const {
  std::lock_guard lock(mutex_);
  return applied_;
}

void SimulationWorker::applyChanges(double t, dae::ModelDae& system) {
  std::lock_guard lock(mutex_);
  for (auto& c : schedule_.applyDue(t, system)) applied_.push_back(std::move(c));
}

bool SimulationWorker::push(const dae::OutputRow& row, const dae::ModelDae& system,
                            const coupling::RowReply* reply) {
  std::lock_guard lock(mutex_);
  if (reply != nullptr) replies_.push_back(*reply);
  if (outputRows_ == 0) startTime_ = row.time;
  lastTime_ = row.time;
  lastEnergy_ = row.energy;
  rows_.push_back(row);
  // the live parameters' values, after the outputs (the row before a change holds the old one)
  for (std::size_t i = 0; i < system.liveParameterCount(); ++i)
    rows_.back().outputs.push_back(system.liveParameter(i));
  ++outputRows_;
  return !stopRequested_.load();
}

void SimulationWorker::run() {
  // the run accounts for energy: the report's balance and Model > Power Flow
  const BuildResult build = buildModel(model_, true, live_);
  if (!build.compiled) {
    error_ = build.errors.empty() ? "build failed" : build.errors.front().text;
    return;
  }
  {
    std::lock_guard lock(mutex_);
    channels_ = build.compiled->channelNames();
    outputs_ = build.compiled->outputNames();
    for (const auto& name : live_) outputs_.push_back("live." + name);
    info_ = build.compiled->info();
  }
  built_ = true;
  Q_EMIT modelBuilt();
  std::unique_ptr<coupling::ViewerCoupling> link;
  try {
    dae::SolverOptions solver = options_;
    if (viewer_) {
      // connect first: the solver grid must hold every frame time
      coupling::CouplingOptions o = *viewer_;
      const std::string channel = o.channel.empty() ? ipc::defaultChannelName() : o.channel;
      Q_EMIT linkStateChanged(
          tr("Connecting to the viewer on pipe '%1' ...").arg(QString::fromStdString(channel)));
      o.onLost = [this](const std::string& why) {
        Q_EMIT linkStateChanged(tr("Viewer lost: %1").arg(QString::fromStdString(why)));
      };
      o.cancelled = [this] { return stopRequested_.load(); };
      try {
        link = std::make_unique<coupling::ViewerCoupling>(model_, *build.compiled, o);
      } catch (const coupling::ConnectCancelled&) {
        Q_EMIT linkStateChanged(tr("Not connected: stopped"));
        throw;
      } catch (const ipc::BindingRefused& e) {
        Q_EMIT linkStateChanged(tr("Not connected: the viewer refused the model"));
        throw std::runtime_error(std::string("the viewer refused the model: ") + e.what());
      } catch (const ipc::LinkError& e) {
        Q_EMIT linkStateChanged(
            tr("Not connected: no viewer on pipe '%1'").arg(QString::fromStdString(channel)));
        throw std::runtime_error(
            connectFailure(e, channel, std::chrono::duration<double>(o.connectTimeout).count()));
      }
      {
        std::lock_guard lock(mutex_);
        probes_ = link->binding().probes;
      }
      Q_EMIT linkStateChanged(connectedMessage(*link, o));
      solver.outputInterval = link->solverInterval(options_.outputInterval);
    }
    const double h = options_.outputInterval;
    result_ = dae::simulateWithSystem(
        *build.compiled, solver, [&](const dae::OutputRow& row, dae::ModelDae& system) {
          if (link) {
            if (stopRequested_.load() || !link->atRow(row, system)) return false;
            if (!coupling::onOutputGrid(row.time, h, solver.endTime)) {
              applyChanges(row.time, system);  // every frame
              return true;
            }
          }
          const bool more = push(row, system, link ? &link->rowReply() : nullptr);
          applyChanges(row.time, system);
          return more;
        });
  } catch (const dae::NonfiniteValueError& e) {
    error_ = std::string("the run stopped: ") + e.what();
  } catch (const dae::SolverError& e) {
    char t[64];
    std::snprintf(t, sizeof t, "%.6g", e.time());
    error_ = std::string("solver failed at t = ") + t + " s: " + e.what();
  } catch (const std::exception& e) {
    error_ = e.what();
  }
  // close the link cleanly (bye), whatever ended the run
  if (link) {
    viewerStats_ = link->finish();
    const QString counts = QString::fromStdString(ipc::summary(*viewerStats_));
    Q_EMIT linkStateChanged(
        viewerStats_->viewerLost
            ? tr("Viewer lost: %1").arg(QString::fromStdString(viewerStats_->lostReason))
            : tr("Viewer session on pipe '%1' closed: %2")
                  .arg(QString::fromStdString(link->channel()), counts));
    if (error_.empty() && viewerStats_->viewerLost &&
        viewer_->pacing.onViewerLost == ipc::ViewerLossPolicy::Stop &&
        result_.run.finalTime < options_.endTime) {
      error_ = "the run stopped at t = " + shortNumber(result_.run.finalTime) +
               " s because the viewer was lost: " + viewerStats_->lostReason;
    }
  }
}

std::string SimulationWorker::statisticsText() const {
  const auto& s = result_.run.statistics;
  char text[512];
  std::snprintf(text, sizeof text,
                "final time %.6g s%s, %ld output rows, %ld events\n"
                "%ld steps, %ld residual evaluations, %ld Jacobians, %ld Newton iterations\n"
                "%ld error test failures, %ld convergence failures, wall time %.3f s",
                result_.run.finalTime, result_.run.stoppedEarly ? " (stopped)" : "", outputRows_,
                result_.events, s.steps, s.residualEvaluations, s.jacobianEvaluations,
                s.nonlinearIterations, s.errorTestFailures, s.nonlinearConvergenceFailures,
                s.wallTimeSeconds);
  std::string out = text;
  const auto g = [](double v) {
    char number[32];
    std::snprintf(number, sizeof number, "%.6g", v);
    return std::string(number);
  };
  for (const auto& c : appliedChanges()) {
    out += "\nlive change at t = " + g(c.time) + " s: " + c.name + " = " + g(c.value) + " (was " +
           g(c.previous) + ")";
  }
  if (viewerStats_) out += "\nviewer: " + ipc::summary(*viewerStats_);
  if (const auto balance = energyBalance()) out += "\n" + dae::describeBalance(*balance);
  return out;
}

std::optional<dae::EnergyBalance> SimulationWorker::energyBalance() const {
  std::lock_guard lock(mutex_);
  if (outputRows_ == 0 || lastEnergy_.size() != info_.energy.size() || info_.energy.empty())
    return std::nullopt;
  return dae::energyBalance(info_.energy, lastEnergy_);
}

PowerFlow SimulationWorker::powerFlow() const {
  std::lock_guard lock(mutex_);
  PowerFlow flow;
  if (outputRows_ == 0 || lastEnergy_.size() != info_.energy.size()) return flow;
  std::size_t bonds = 0;
  for (const auto& c : info_.causality) bonds = std::max(bonds, c.bond + 1);
  flow.causality = info_.causality;
  flow.meanPower = dae::meanBondPower(info_.energy, lastEnergy_, lastTime_ - startTime_, bonds);
  flow.duration = lastTime_ - startTime_;
  return flow;
}

}  // namespace bondsim::modeller
