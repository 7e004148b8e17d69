// IdaSession: the output loop on the grid t0 + k*h, root events and IDAReInit
#include <ida/ida.h>
#include <nvector/nvector_serial.h>

#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <vector>

#include "ida_diagnostics.h"
#include "ida_output_grid.h"
#include "ida_session.h"
#include "number_format.h"

namespace bondsim::dae::detail {

RunResult IdaSession::run(const OutputCallback& output) {
  if (system_.quadratureCount() > 0) return runStepwise(output);
  const auto started = std::chrono::steady_clock::now();
  const OutputGrid grid(options_.startTime, options_.outputInterval, options_.endTime);
  callbacks_.idaMessage.clear();
  callbacks_.idaWarnings.clear();
  callbacks_.callbackFailure.clear();

  // start: initial guesses, then consistent values toward the first output time
  const auto emit = [&](double t) { return output ? output(t, w(), wdot()) : true; };
  RunResult result;
  result.finalTime = grid.t0;
  system_.resetDiscreteState();
  system_.initialValues(w(), wdot());
  restart(grid.t0, grid.time(1), options_.computeConsistentInitialValues);
  bool running = emit(grid.t0);
  double restartedAt = grid.t0;
  if (running && system_.takeInputChange())
    handleEvent(grid.t0, grid.time(1), result, false, true, OutputCallback{});
  long long k = 1;
  while (running && k <= grid.count) {
    const double tout = grid.time(k);
    // a restart exactly at an output time: IDA cannot step zero length, report directly (the
    // event rows, when asked for, have reported it already)
    if (restartedAt == result.finalTime && tooClose(tout, restartedAt)) {
      if (!(options_.eventRows && eventRowTime_ == restartedAt)) running = emit(tout);
      ++k;
      continue;
    }
    double tret = result.finalTime;
    const int flag = IDASolve(ida_.get(), tout, &tret, y_.get(), yp_.get(), IDA_NORMAL);
    checkSolve(flag, "IDASolve", tret);
    result.finalTime = tret;
    if (flag == IDA_ROOT_RETURN) {
      const RootResponse response = handleEvent(tret, tout, result, true, false, output);
      if (response == RootResponse::kStop) running = false;
      if (response == RootResponse::kReinitialise) restartedAt = tret;
      continue;
    }
    // a mode due here that no root reported (its switching function sat on zero): the row
    // carries the values after it
    if (system_.eventDue(tret, w(), wdot())) {
      const RootResponse response = handleEvent(tret, tout, result, false, false, output);
      if (response == RootResponse::kStop) break;
      if (response == RootResponse::kReinitialise) restartedAt = tret;
      if (options_.eventRows && eventRowTime_ == tret) {
        ++k;
        continue;
      }
    }
    running = emit(tret);
    ++k;
    // an input changed by the output call (a viewer's reply) holds from here on
    if (running && system_.takeInputChange()) {
      const double next = k <= grid.count ? grid.time(k) : tret;
      handleEvent(tret, next, result, false, true, OutputCallback{});
      restartedAt = tret;
    }
  }
  return finish(result, running, started);
}

RunResult IdaSession::finish(RunResult& result, bool running,
                             std::chrono::steady_clock::time_point started) const {
  result.stoppedEarly = !running;
  result.warnings = callbacks_.idaWarnings;
  addStatistics(result.statistics);
  result.statistics.wallTimeSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

RootResponse IdaSession::handleEvent(double t, double tout, RunResult& result, bool root,
                                     bool forceRestart, const OutputCallback& output) {
  std::vector<int> found(system_.rootCount(), 0);
  if (root) {
    ++result.statistics.rootEvents;
    check(IDAGetRootInfo(ida_.get(), found.data()), "IDAGetRootInfo", t);
  }
  // the row before the event carries the modes before it (a root that changes nothing leaves
  // this one row)
  const bool rows = options_.eventRows && output;
  if (rows && !output(t, w(), wdot())) return RootResponse::kStop;
  RootResponse response = RootResponse::kContinue;
  try {
    response = system_.onRoot(t, found, w(), wdot());
  } catch (const std::exception& e) {
    throw SolverError("event at t = " + formatNumber(t) + ": " + e.what(), t);
  }
  if (response == RootResponse::kReinitialise || forceRestart) {
    // counters restart with IDAReInit: bank them first
    addStatistics(result.statistics);
    ++result.statistics.reinitialisations;
    const double toward = tooClose(tout, t) ? t + options_.outputInterval : tout;
    restart(t, toward, true);
  }
  if (rows && response == RootResponse::kReinitialise) {
    if (!output(t, w(), wdot())) response = RootResponse::kStop;
    eventRowTime_ = t;
  }
  return response;
}

}  // namespace bondsim::dae::detail
