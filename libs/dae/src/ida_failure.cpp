// IdaSession: return-code checks and the SolverError that names time, flag and suspects
#include <nvector/nvector_serial.h>

#include <cmath>
#include <exception>

#include "ida_diagnostics.h"
#include "ida_failure_report.h"
#include "ida_session.h"
#include "number_format.h"

namespace bondsim::dae::detail {

namespace {

constexpr std::size_t kSuspectCount = 3;

}  // namespace

std::string IdaSession::describeZeroJacobianLines(double t, std::span<const double> wn,
                                                  std::span<const double> wdotn) const {
  if (options_.jacobian != JacobianMode::kAnalyticSparseKlu) return {};
  // an all-zero row or column makes the iteration matrix structurally singular
  double cj = 1.0;
  if (IDAGetCurrentCj(ida_.get(), &cj) != IDA_SUCCESS || !(cj > 0.0)) cj = 1.0;
  const SparsePattern& pattern = system_.jacobianPattern();
  std::vector<double> values(pattern.nonZeros(), 0.0);
  system_.jacobian(t, wn, wdotn, cj, values);
  std::vector<bool> rowUsed(n_, false);
  std::vector<std::string> zeroColumns;
  for (std::size_t j = 0; j < n_; ++j) {
    bool used = false;
    for (std::size_t k = pattern.columnStarts()[j]; k < pattern.columnStarts()[j + 1]; ++k) {
      if (values[k] != 0.0) used = rowUsed[pattern.rowIndices()[k]] = true;
    }
    if (!used) zeroColumns.push_back(system_.unknownName(j));
  }
  std::string text;
  const auto list = [](const std::vector<std::string>& names) {
    std::string joined;
    for (const auto& name : names) joined += (joined.empty() ? "" : ", ") + name;
    return joined;
  };
  std::vector<std::string> zeroRows;
  for (std::size_t i = 0; i < n_; ++i) {
    if (!rowUsed[i]) zeroRows.push_back(system_.equationName(i));
  }
  if (!zeroRows.empty()) text += "; equations with an all-zero Jacobian row: " + list(zeroRows);
  if (!zeroColumns.empty()) {
    text += "; unknowns with an all-zero Jacobian column: " + list(zeroColumns);
  }
  return text;
}

void IdaSession::check(int flag, const char* call, double t) {
  if (flag < 0) fail(idaFlagName(flag), call, t, false);
}

void IdaSession::checkSolve(int flag, const char* call, double t) {
  if (flag < 0) fail(idaFlagName(flag), call, t, true);
}

void IdaSession::checkLinearSolver(int flag, const char* call, double t) {
  if (flag < 0) fail(linearSolverFlagName(flag), call, t, false);
}

void IdaSession::fail(const std::string& flagName, const char* call, double t, bool withSuspects) {
  std::string message =
      std::string("IDA failed in ") + call + " at t = " + formatNumber(t) + ": " + flagName;
  if (!callbacks_.idaMessage.empty()) message += " (" + callbacks_.idaMessage + ")";
  if (!callbacks_.callbackFailure.empty()) {
    message += "; first model failure at t = " + formatNumber(callbacks_.callbackFailureTime) +
               ": " + callbacks_.callbackFailure;
  }
  std::vector<Suspect> unknowns;
  std::vector<Suspect> equations;
  if (withSuspects) {
    void* ida = ida_.get();
    const VectorHandle scratch(N_VClone(y_.get()));
    const VectorHandle weights(N_VClone(y_.get()));
    long steps = 0;
    // unknowns: weighted local error estimate of the last attempted step
    if (scratch && weights && IDAGetNumSteps(ida, &steps) == IDA_SUCCESS && steps > 0 &&
        IDAGetErrWeights(ida, weights.get()) == IDA_SUCCESS &&
        IDAGetEstLocalErrors(ida, scratch.get()) == IDA_SUCCESS) {
      N_VProd(scratch.get(), weights.get(), scratch.get());
      N_VAbs(scratch.get(), scratch.get());
      unknowns = largestEntries(
          {N_VGetArrayPointer(scratch.get()), n_},
          [&](std::size_t i) { return system_.unknownName(i); }, kSuspectCount);
    }
    // equations: residual at the last accepted solution (before any step: the values given)
    const VectorHandle lastW(N_VClone(y_.get()));
    const VectorHandle lastWdot(N_VClone(y_.get()));
    if (scratch && lastW && lastWdot) {
      double tn = t;
      const bool stepped = steps > 0 && IDAGetCurrentTime(ida, &tn) == IDA_SUCCESS &&
                           IDAGetDky(ida, tn, 0, lastW.get()) == IDA_SUCCESS &&
                           IDAGetDky(ida, tn, 1, lastWdot.get()) == IDA_SUCCESS;
      if (!stepped) {
        N_VScale(1.0, y_.get(), lastW.get());
        N_VScale(1.0, yp_.get(), lastWdot.get());
      }
      const std::span<const double> wn(N_VGetArrayPointer(lastW.get()), n_);
      const std::span<const double> wdotn(N_VGetArrayPointer(lastWdot.get()), n_);
      const std::span<double> r(N_VGetArrayPointer(scratch.get()), n_);
      try {
        system_.residual(tn, wn, wdotn, r);
        equations = largestEntries(
            r, [&](std::size_t i) { return system_.equationName(i); }, kSuspectCount);
        for (auto& suspect : equations) suspect.value = std::abs(suspect.value);
        if (flagName == "IDA_LSETUP_FAIL") message += describeZeroJacobianLines(tn, wn, wdotn);
      } catch (const std::exception&) {
        equations.clear();  // already reported through callbackFailure
      }
    }
    if (!unknowns.empty()) {
      message += "; largest weighted local errors: " + describeSuspects(unknowns);
    }
    if (!equations.empty()) message += "; largest residuals: " + describeSuspects(equations);
    // the accepted values satisfy the equations: the step that failed says more
    std::vector<Suspect> iterate;
    if (steps > 0) {
      TriedStep tried = residualsOfTriedStep(ida, system_, n_, kSuspectCount);
      iterate = std::move(tried.equations);
      if (!iterate.empty()) {
        message +=
            "; largest residuals of the step tried last (to t = " + formatNumber(tried.time) +
            "): " + describeSuspects(iterate);
      }
    }
    if (!iterate.empty()) {
      // blame the iterate's equations when the accepted values leave nothing, or less
      if (equations.empty() || iterate.front().value > equations.front().value) {
        equations = std::move(iterate);
      }
    }
  }
  throw SolverError(message, t, flagName, std::move(unknowns), std::move(equations));
}

}  // namespace bondsim::dae::detail
