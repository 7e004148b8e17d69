#include "run_command.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <memory>

#include "bondsim/bondgraph/model_error.h"
#include "bondsim/coupling/frame_grid.h"
#include "bondsim/coupling/viewer_coupling.h"
#include "bondsim/dae/energy_balance.h"
#include "bondsim/dae/model_dae.h"
#include "bondsim/dae/nonfinite_check.h"
#include "bondsim/dae/parameter_changes.h"
#include "bondsim/dae/simulation.h"
#include "bondsim/dae/solver_error.h"
#include "bondsim/files/output_path.h"
#include "bondsim/ipc/channel_name.h"
#include "bondsim/ipc/link_error.h"
#include "csv_writer.h"
#include "model_loading.h"
#include "plot_output.h"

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
  s.eventRows = o.eventRows;
  s.allowNonfinite = o.allowNonfinite;
  s.jacobian = o.denseJacobian ? dae::JacobianMode::kDenseDifferenceQuotient
                               : dae::JacobianMode::kAnalyticSparseKlu;
  return s;
}

// six significant digits: a grid time k h prints as 46.66, not 46.660000000000004
std::string shortTime(double t) {
  char text[32];
  const auto printed = std::to_chars(text, text + sizeof text, t, std::chars_format::general, 6);
  return std::string(text, printed.ptr);
}

// compiles with the live parameters of --change; their errors name the option
dae::CompiledModel compileLive(const LoadedModel& loaded, const dae::CompileOptions& compile) {
  try {
    return compileLoaded(loaded, compile);
  } catch (const bondgraph::ModelError& e) {
    const std::string what = e.what();
    if (compile.liveParameters.empty() || what.find(" live") == std::string::npos) throw;
    throw std::runtime_error("--change: " + what);
  }
}

}  // namespace

int runSimulation(const RunOptions& options, std::ostream& out, std::ostream& err) {
  std::unique_ptr<CsvWriter> csv;
  try {
    const LoadedModel loaded = loadModel(options.model);
    dae::CompileOptions compile;
    compile.eliminateTrivialEquations = options.eliminate;
    compile.reduceIndex = options.reduceIndex;
    compile.parameterOverrides = options.overrides;
    compile.energy = options.energy;
    dae::ParameterSchedule schedule;
    for (const auto& c : options.changes) {
      if (std::find(compile.liveParameters.begin(), compile.liveParameters.end(), c.name) ==
          compile.liveParameters.end())
        compile.liveParameters.push_back(c.name);
      schedule.add(c);
    }
    const dae::CompiledModel compiled = compileLive(loaded, compile);
    dae::SolverOptions solver = solverOptions(loaded.model, options);
    solver.validate();
    for (const auto& c : options.changes) {
      if (c.time > solver.endTime) {
        throw std::runtime_error("--change '" + formatCsvNumber(c.time) + ":" + c.name + "=" +
                                 formatCsvNumber(c.value) + "': the time " +
                                 formatCsvNumber(c.time) + " s is after the run's end at " +
                                 formatCsvNumber(solver.endTime) + " s");
      }
    }
    const double outputInterval = solver.outputInterval;

    // live coupling: the solver runs on a grid that holds every frame time k / fps
    std::unique_ptr<coupling::ViewerCoupling> session;
    if (options.connect) {
      coupling::CouplingOptions link;
      link.channel = options.channel;
      link.pacing.fps = options.fps;
      link.pacing.mode = ipc::parsePacingMode(options.pace);
      link.pacing.onViewerLost = ipc::parseViewerLossPolicy(options.onViewerLost);
      link.connectTimeout =
          std::chrono::milliseconds(static_cast<long>(options.connectTimeout * 1000));
      link.viewerTimeout =
          std::chrono::milliseconds(static_cast<long>(options.viewerTimeout * 1000));
      link.onLost = [&err](const std::string& why) {
        err << "bondsim-cli: viewer lost: " << why << "\n";
      };
      session = std::make_unique<coupling::ViewerCoupling>(loaded.model, compiled, link);
      for (const auto& w : session->link().bindingReport().warnings) {
        err << "bondsim-cli: viewer: " << w << "\n";
      }
      solver.outputInterval = session->solverInterval(outputInterval);
      if (!options.quiet) {
        err << "bondsim-cli: connected to viewer channel '" << session->channel() << "' at "
            << formatCsvNumber(options.fps) << " FPS, " << options.pace << " pacing\n";
      }
    }
    if (!options.quiet) err << "bondsim-cli: " << compiled.sizeReport() << "\n";

    std::vector<std::string> header{"time"};
    for (const auto& c : compiled.channelNames()) header.push_back(c);
    for (const auto& o : compiled.outputNames()) header.push_back(o);
    // --energy: every energy column but the per-bond integrals, after the outputs
    const std::vector<dae::EnergyColumn> energy = compiled.info().energy;
    std::vector<std::size_t> energyColumns;
    for (std::size_t i = 0; i < energy.size(); ++i) {
      if (energy[i].role == dae::EnergyRole::BondFlow) continue;
      energyColumns.push_back(i);
      header.push_back(energy[i].name);
    }
    // every live parameter's value at each row (the row before a change holds the old one)
    for (const auto& name : compiled.info().liveParameters) header.push_back("live." + name);
    std::vector<double> lastEnergy;
    // connected: how many frames the reply each row holds lags it (nan before the first)
    if (session) header.push_back(session->binding().blockName + ".delay_frames");
    coupling::ReplyDelayStats delays;  // over the CSV's rows
    // refuse an output path that cannot be replaced before the run, not after it
    if (!options.plot.empty()) (void)files::resolveOutputPath(options.plot);
    if (!options.csv.empty()) csv = std::make_unique<CsvWriter>(options.csv, header);
    PlotCollector plot(compiled.channelNames(), compiled.outputNames());

    const auto start = Clock::now();
    auto lastReport = start;
    std::vector<double> row;
    // a change due at a row restarts the solver at that row's time
    const auto applyChanges = [&](double t, dae::ModelDae& system) {
      for (const auto& c : schedule.applyDue(t, system)) {
        if (options.quiet) continue;
        err << "bondsim-cli: at t = " << shortTime(c.time) << " s: " << c.name << " = "
            << formatCsvNumber(c.value) << " (was " << formatCsvNumber(c.previous) << ")\n";
      }
    };
    const dae::SimulationResult result = dae::simulateWithSystem(
        compiled, solver, [&](const dae::OutputRow& r, dae::ModelDae& system) {
          if (session) {
            if (!session->atRow(r, system)) return false;
            if (!coupling::onOutputGrid(r.time, outputInterval, solver.endTime)) {
              // between output rows, at every frame: the picture follows a change at once
              applyChanges(r.time, system);
              return true;
            }
          }
          row.assign(1, r.time);
          row.insert(row.end(), r.channels.begin(), r.channels.end());
          row.insert(row.end(), r.outputs.begin(), r.outputs.end());
          for (const std::size_t i : energyColumns) row.push_back(r.energy[i]);
          for (std::size_t i = 0; i < system.liveParameterCount(); ++i)
            row.push_back(system.liveParameter(i));
          if (session) {
            row.push_back(session->rowReply().delayFrames);
            delays.add(session->rowReply());
          }
          lastEnergy = r.energy;
          if (csv) csv->addRow(row);
          applyChanges(r.time, system);
          if (!options.plot.empty()) plot.add(r);
          // progress once a second, for runs that last
          const auto now = Clock::now();
          if (!options.quiet && now - lastReport > std::chrono::seconds(1)) {
            lastReport = now;
            const double span = solver.endTime - solver.startTime;
            err << "bondsim-cli: t = " << shortTime(r.time) << " s ("
                << static_cast<int>(100.0 * (r.time - solver.startTime) / span) << " %)\n";
          }
          return true;
        });
    if (csv) csv->finish();
    bool lostViewer = false;
    if (session) {
      const auto stats = session->finish();
      if (!options.quiet) {
        err << "bondsim-cli: " << ipc::summary(stats) << "\n";
        const auto& d = delays;
        err << "bondsim-cli: probe reply delay in frames: mean "
            << formatCsvNumber(std::round(d.meanFrames() * 1000) / 1000) << ", max "
            << formatCsvNumber(d.maxFrames()) << " (" << d.rows() << " rows; column "
            << session->binding().blockName << ".delay_frames)\n";
      }
      lostViewer = session->viewerLost();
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
          << "wall time " << formatCsvNumber(st.wallTimeSeconds) << " s\n";
    }
    if (options.energy && !options.quiet && lastEnergy.size() == energy.size()) {
      err << "bondsim-cli: " << dae::describeBalance(dae::energyBalance(energy, lastEnergy))
          << "\n";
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
  } catch (const dae::NonfiniteValueError& e) {
    err << "bondsim-cli: the run stopped: " << e.what() << " (--allow-nonfinite runs on)\n";
  } catch (const dae::SolverError& e) {
    err << "bondsim-cli: solver failed: " << e.what() << "\n";
  } catch (const std::exception& e) {
    err << "bondsim-cli: " << e.what() << "\n";
  }
  // keep what was computed before the failure under <out>.partial
  if (csv) {
    err << "bondsim-cli: the rows computed so far are in " << csv->partialPath().string() << "\n";
  }
  return 1;
}

}  // namespace bondsim::cli
