#include "run_command.h"

#include <chrono>
#include <memory>

#include <cmath>

#include "bondsim/dae/model_dae.h"
#include "bondsim/dae/simulation.h"
#include "bondsim/dae/solver_error.h"
#include "bondsim/ipc/channel_name.h"
#include "bondsim/ipc/link_error.h"
#include "bondsim/ipc/pacing.h"
#include "bondsim/ipc/simulator_link.h"
#include "csv_writer.h"
#include "model_loading.h"
#include "plot_output.h"
#include "viewer_binding.h"

namespace bondsim::cli {

namespace {

using Clock = std::chrono::steady_clock;

// the model's stored settings with the command line on top
dae::SolverOptions solverOptions(const bondgraph::Model& model, const RunOptions& o) {
  dae::SolverOptions s = dae::solverOptionsFor(model);
  if (o.endTime) s.endTime = *o.endTime;
  if (o.outputInterval) s.outputInterval = *o.outputInterval;
  if (o.maxStep) s.maxStep = *o.maxStep;
  if (o.initialStep) s.initialStep = *o.initialStep;
  if (o.relTol) s.relativeTolerance = *o.relTol;
  if (o.absTol) s.absoluteTolerance = *o.absTol;
  s.suppressAlgebraicErrorTest = s.suppressAlgebraicErrorTest || o.suppressAlgebraic;
  s.jacobian = o.denseJacobian ? dae::JacobianMode::kDenseDifferenceQuotient
                               : dae::JacobianMode::kAnalyticSparseKlu;
  return s;
}

// true when t is a whole multiple of h (relative 1e-9), or the end time
bool onGrid(double t, double h, double end) {
  const double k = t / h;
  return std::abs(k - std::round(k)) <= 1e-9 * std::max(1.0, k) || t == end;
}

// the coarsest grid holding both the output grid h and the frame grid 1/fps
double commonGrid(double h, double fps) {
  const double frame = 1.0 / fps;
  for (int n = 1; n <= 1000; ++n) {
    const double g = frame / n;
    if (g > h * (1 + 1e-12)) continue;
    const double m = h / g;
    if (std::abs(m - std::round(m)) <= 1e-9 * m) return g;
  }
  throw std::runtime_error("the output interval " + formatCsvNumber(h) +
                           " s and the frame interval 1/" + formatCsvNumber(fps) +
                           " s have no common grid; choose an output interval that divides it");
}

// a viewer session for the run: the link, its pacer and the name mapping
struct Session {
  ViewerBinding binding;
  std::optional<ipc::SimulatorLink> link;
  std::optional<ipc::FramePacer> pacer;
  double appliedReply = -1.0;  // frame time of the reply last copied into the model, s
};

}  // namespace

int runSimulation(const RunOptions& options, std::ostream& out, std::ostream& err) {
  std::unique_ptr<CsvWriter> csv;
  try {
    const LoadedModel loaded = loadModel(options.model);
    dae::CompileOptions compile;
    compile.eliminateTrivialEquations = options.eliminate;
    compile.parameterOverrides = options.overrides;
    const dae::CompiledModel compiled = compileLoaded(loaded, compile);
    dae::SolverOptions solver = solverOptions(loaded.model, options);
    solver.validate();
    const double outputInterval = solver.outputInterval;

    // live coupling: the solver runs on a grid that holds every frame time k / fps
    std::optional<Session> session;
    if (options.connect) {
      session.emplace();
      session->binding = bindToViewer(loaded.model, compiled);
      const std::string channel =
          options.channel.empty() ? ipc::defaultChannelName() : options.channel;
      session->link.emplace(ipc::SimulatorLink::connect(
          channel, session->binding.hello,
          std::chrono::milliseconds(static_cast<long>(options.connectTimeout * 1000))));
      for (const auto& w : session->link->bindingReport().warnings) {
        err << "bondsim-cli: viewer: " << w << "\n";
      }
      session->link->setLostHandler(
          [&err](const std::string& why) { err << "bondsim-cli: viewer lost: " << why << "\n"; });
      ipc::PacingOptions pacing;
      pacing.fps = options.fps;
      pacing.mode = ipc::parsePacingMode(options.pace);
      pacing.onViewerLost = ipc::parseViewerLossPolicy(options.onViewerLost);
      session->pacer.emplace(*session->link, pacing);
      solver.outputInterval = commonGrid(outputInterval, options.fps);
      if (!options.quiet) {
        err << "bondsim-cli: connected to viewer channel '" << channel << "' at "
            << formatCsvNumber(options.fps) << " FPS, " << options.pace << " pacing\n";
      }
    }
    if (!options.quiet) err << "bondsim-cli: " << compiled.sizeReport() << "\n";

    std::vector<std::string> header{"time"};
    for (const auto& c : compiled.channelNames()) header.push_back(c);
    for (const auto& o : compiled.outputNames()) header.push_back(o);
    if (!options.csv.empty()) csv = std::make_unique<CsvWriter>(options.csv, header);
    PlotCollector plot(compiled.channelNames(), compiled.outputNames());

    const auto start = Clock::now();
    auto lastReport = start;
    std::vector<double> row;
    std::vector<double> joints;
    const dae::SimulationResult result = dae::simulateWithSystem(
        compiled, solver, [&](const dae::OutputRow& r, dae::ModelDae& system) {
          if (session) {
            // frame out, then the newest reply into the ipc outputs (sample and hold)
            joints.clear();
            for (std::size_t c : session->binding.channels) joints.push_back(r.channels[c]);
            if (session->pacer->atOutput(r.time, joints) == ipc::PaceAction::Stop) return false;
            const auto& reply = session->link->lastReply();
            if (reply && reply->frameTime != session->appliedReply) {
              session->appliedReply = reply->frameTime;
              for (const ProbeSource& p : session->binding.probes) {
                const double v = p.probe < 0         ? reply->frameTime
                                 : p.coordinate == 0 ? reply->probes[p.probe].x
                                 : p.coordinate == 1 ? reply->probes[p.probe].y
                                                     : reply->probes[p.probe].z;
                system.setExternalInput(p.external, v);
              }
            }
            if (!onGrid(r.time, outputInterval, solver.endTime)) return true;
          }
          row.assign(1, r.time);
          row.insert(row.end(), r.channels.begin(), r.channels.end());
          row.insert(row.end(), r.outputs.begin(), r.outputs.end());
          if (csv) csv->addRow(row);
          if (!options.plot.empty()) plot.add(r);
          // progress once a second, for runs that last
          const auto now = Clock::now();
          if (!options.quiet && now - lastReport > std::chrono::seconds(1)) {
            lastReport = now;
            const double span = solver.endTime - solver.startTime;
            err << "bondsim-cli: t = " << formatCsvNumber(r.time) << " s ("
                << static_cast<int>(100.0 * (r.time - solver.startTime) / span) << " %)\n";
          }
          return true;
        });
    if (csv) csv->finish();
    bool lostViewer = false;
    if (session) {
      const auto stats = session->pacer->finish();
      if (!options.quiet) err << "bondsim-cli: " << ipc::summary(stats) << "\n";
      lostViewer = session->link->viewerLost();
      session->link->close();
    }
    if (!options.plot.empty() && options.plotXY.empty()) {
      plot.save(options.plot, options.plotSize, loaded.model.name);
    } else if (!options.plot.empty()) {
      plot.saveXY(options.plot, options.plotSize, loaded.model.name, options.plotXY);
    }

    const auto& st = result.run.statistics;
    if (!options.quiet) {
      err << "bondsim-cli: done at t = " << formatCsvNumber(result.run.finalTime)
          << " s: " << result.rows << " rows, " << st.steps << " steps, " << st.residualEvaluations
          << " residual evaluations, " << st.jacobianEvaluations << " Jacobian evaluations, "
          << st.errorTestFailures << " error-test failures, " << st.nonlinearConvergenceFailures
          << " convergence failures, " << result.events << " events, "
          << (st.quadratureEvaluations > 0
                  ? std::to_string(st.quadratureEvaluations) + " quadrature evaluations, "
                  : std::string())
          << "wall time "
          << formatCsvNumber(st.wallTimeSeconds) << " s\n";
    }
    (void)out;
    if (lostViewer && options.onViewerLost == "stop") {
      err << "bondsim-cli: the run stopped at t = " << formatCsvNumber(result.run.finalTime)
          << " s because the viewer was lost (--on-viewer-lost stop)\n";
      return 1;
    }
    return 0;
  } catch (const ipc::BindingRefused& e) {
    err << "bondsim-cli: the viewer refused the model: " << e.what() << "\n";
  } catch (const dae::SolverError& e) {
    err << "bondsim-cli: solver failed: " << e.what() << "\n";
  } catch (const std::exception& e) {
    err << "bondsim-cli: " << e.what() << "\n";
  }
  // keep what was computed before the failure under <out>.partial
  if (csv) err << "bondsim-cli: the rows computed so far are in " << options.csv << ".partial\n";
  return 1;
}

}  // namespace bondsim::cli
