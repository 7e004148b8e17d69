// IdaSession::runStepwise: one IDA step at a time, so that quadratures are integrated over each
// step from IDA's interpolating polynomial, and outputs are interpolated on the grid
#include <ida/ida.h>
#include <nvector/nvector_serial.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "ida_output_grid.h"
#include "ida_session.h"
#include "ida_step_polynomial.h"
#include "quadrature_rule.h"

namespace bondsim::dae::detail {

RunResult IdaSession::runStepwise(const OutputCallback& output) {
  const auto started = std::chrono::steady_clock::now();
  const OutputGrid grid(options_.startTime, options_.outputInterval, options_.endTime);
  callbacks_.idaMessage.clear();
  callbacks_.idaWarnings.clear();
  callbacks_.callbackFailure.clear();
  void* ida = ida_.get();
  const double t0 = grid.t0;

  // w and w' between IDA's steps come from its polynomial
  const VectorHandle at(created(N_VClone(y_.get()), "the interpolation vector", t0));
  const VectorHandle rateAt(created(N_VClone(y_.get()), "the interpolation vector", t0));
  const std::span<double> wAt(N_VGetArrayPointer(at.get()), n_);
  const std::span<double> wdotAt(N_VGetArrayPointer(rateAt.get()), n_);
  const auto interpolate = [&](double t) {
    check(IDAGetDky(ida, t, 0, at.get()), "IDAGetDky", t);
    check(IDAGetDky(ida, t, 1, rateAt.get()), "IDAGetDky", t);
  };
  const std::size_t nq = system_.quadratureCount();
  std::vector<double> q(nq);
  QuadratureRule rule(
      nq, options_.relativeTolerance, options_.absoluteTolerance,
      [this](std::size_t i) { return system_.quadratureName(i); }, {}, options_.allowNonfinite);
  StepPolynomial step(n_);
  std::vector<double> wStep(n_), wdotStep(n_);
  const std::vector<std::size_t> inputs = system_.quadratureInputs();
  const QuadratureRule::Rates rates = [&](double t, std::span<double> out) {
    step.evaluate(t, inputs, wStep, wdotStep);
    system_.quadratureRates(t, wStep, wdotStep, out);
  };
  RunResult result;
  double tq = t0;  // the time q belongs to
  const auto advance = [&](double t) {
    result.statistics.quadratureEvaluations += rule.integrate(rates, tq, t, q);
    tq = t;
    system_.setQuadratures(q);
  };

  // start: initial guesses, then consistent values toward the first output time
  result.finalTime = t0;
  system_.resetDiscreteState();
  system_.initialValues(w(), wdot());
  system_.initialQuadratures(q);
  system_.setQuadratures(q);
  restart(t0, grid.time(1), options_.computeConsistentInitialValues);
  bool running = output ? output(t0, w(), wdot()) : true;
  double restartedAt = t0;
  if (running && system_.takeInputChange())
    handleEvent(t0, grid.time(1), result, false, true, OutputCallback{});
  long long k = 1;
  while (running && k <= grid.count) {
    // a restart exactly at an output time: report the values after it directly
    if (restartedAt == tq && tooClose(grid.time(k), restartedAt)) {
      running = output ? output(grid.time(k), w(), wdot()) : true;
      result.finalTime = grid.time(k);
      ++k;
      continue;
    }
    double tret = tq;
    const int flag = IDASolve(ida, grid.time(k), &tret, y_.get(), yp_.get(), IDA_ONE_STEP);
    checkSolve(flag, "IDASolve", tret);
    const bool root = flag == IDA_ROOT_RETURN;
    if (const int sampled = step.sample(ida, at.get()); sampled != 0) {
      checkSolve(sampled, "IDAGetDky", tret);
    }
    // the grid times this step passed (one at the root itself comes after the root's restart)
    bool rewound = false;
    while (running && k <= grid.count &&
           (grid.time(k) < tret || (!root && tooClose(grid.time(k), tret)))) {
      const double t = grid.time(k);
      advance(t);
      interpolate(t);
      // a mode due here that no root reported: restart at t, the row carries the values after
      // it, and the step past t is discarded
      if (system_.eventDue(t, wAt, wdotAt)) {
        std::copy(wAt.begin(), wAt.end(), w().begin());
        std::copy(wdotAt.begin(), wdotAt.end(), wdot().begin());
        const RootResponse response =
            handleEvent(t, k < grid.count ? grid.time(k + 1) : t, result, false, true, output);
        if (response == RootResponse::kStop) {
          running = false;
          break;
        }
        result.finalTime = t;
        restartedAt = t;
        rewound = true;
        if (!(options_.eventRows && eventRowTime_ == t))
          running = output ? output(t, w(), wdot()) : true;
        ++k;
        if (running && system_.takeInputChange())
          handleEvent(t, k <= grid.count ? grid.time(k) : t, result, false, true, OutputCallback{});
        break;
      }
      running = output ? output(t, wAt, wdotAt) : true;
      result.finalTime = t;
      ++k;
      // an input changed by the output call holds from t on: the step past t is discarded
      if (running && system_.takeInputChange()) {
        std::copy(wAt.begin(), wAt.end(), w().begin());
        std::copy(wdotAt.begin(), wdotAt.end(), wdot().begin());
        handleEvent(t, k <= grid.count ? grid.time(k) : t, result, false, true, OutputCallback{});
        restartedAt = t;
        rewound = true;
        break;
      }
    }
    if (!running) break;
    if (rewound) continue;
    advance(tret);
    if (root) {
      const double tout = k <= grid.count ? grid.time(k) : tret;
      const RootResponse response = handleEvent(tret, tout, result, true, false, output);
      if (response == RootResponse::kStop) running = false;
      if (response == RootResponse::kReinitialise) restartedAt = tret;
    }
  }
  return finish(result, running, started);
}

}  // namespace bondsim::dae::detail
