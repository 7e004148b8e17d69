#include "ida_session.h"

#include <ida/ida.h>
#include <ida/ida_ls.h>
#include <nvector/nvector_serial.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>

#include "ida_diagnostics.h"
#include "number_format.h"

namespace bondsim::dae::detail {

namespace {
// absolute tolerance of an unknown left out of the error test: its weight 1/atol is ~0
constexpr double kUntestedTolerance = 1e30;
}  // namespace

IdaSession::IdaSession(DaeSystem& system, const SolverOptions& options)
    : system_(system), options_(options), n_(system.size()) {
  options_.validate();
  const double t0 = options_.startTime;
  if (n_ == 0) throw SolverError("the DAE system has no unknowns", t0);
  if (system_.differentialMask().size() != n_) {
    throw SolverError("differentialMask() has " +
                          std::to_string(system_.differentialMask().size()) +
                          " entries, the system has " + std::to_string(n_) + " unknowns",
                      t0);
  }
  callbacks_.system = &system_;
  callbacks_.size = n_;

  // context and vectors
  SUNContext rawContext = nullptr;
  if (SUNContext_Create(nullptr, &rawContext) != 0 || rawContext == nullptr) {
    throw SolverError("SUNContext_Create failed", t0);
  }
  context_.reset(rawContext);
  const auto length = static_cast<sunindextype>(n_);
  y_.reset(created(N_VNew_Serial(length, context_.get()), "the N_Vector w", t0));
  yp_.reset(created(N_VNew_Serial(length, context_.get()), "the N_Vector w'", t0));
  id_.reset(created(N_VNew_Serial(length, context_.get()), "the N_Vector id", t0));
  N_VConst(0.0, y_.get());
  N_VConst(0.0, yp_.get());
  const auto mask = system_.differentialMask();
  double* id = N_VGetArrayPointer(id_.get());
  for (std::size_t i = 0; i < n_; ++i) id[i] = mask[i] ? 1.0 : 0.0;

  // IDA itself
  ida_.reset(created(IDACreate(context_.get()), "the IDA memory", t0));
  check(IDASetErrHandlerFn(ida_.get(), errorHandler, &callbacks_), "IDASetErrHandlerFn", t0);
  check(IDAInit(ida_.get(), residualCallback, t0, y_.get(), yp_.get()), "IDAInit", t0);
  check(IDASetUserData(ida_.get(), &callbacks_), "IDASetUserData", t0);
  createLinearSolver();
  configure();
}

void IdaSession::configure() {
  const double t0 = options_.startTime;
  void* ida = ida_.get();
  const std::vector<bool> controlled = system_.errorControlMask();
  if (!controlled.empty() && controlled.size() != n_) {
    throw SolverError("errorControlMask() has " + std::to_string(controlled.size()) +
                          " entries, the system has " + std::to_string(n_) + " unknowns",
                      t0);
  }
  const std::vector<UnknownTolerance> own = system_.unknownTolerances();
  if (!own.empty() && own.size() != n_) {
    throw SolverError("unknownTolerances() has " + std::to_string(own.size()) +
                          " entries, the system has " + std::to_string(n_) + " unknowns",
                      t0);
  }
  const bool allControlled =
      std::find(controlled.begin(), controlled.end(), false) == controlled.end();
  if (options_.absoluteTolerancePerUnknown.empty() && allControlled && own.empty()) {
    check(IDASStolerances(ida, options_.relativeTolerance, options_.absoluteTolerance),
          "IDASStolerances", t0);
  } else {
    std::vector<double> atol = options_.absoluteTolerancePerUnknown;
    if (atol.empty()) atol.assign(n_, options_.absoluteTolerance);
    if (atol.size() != n_) {
      throw SolverError("SolverOptions.absoluteTolerancePerUnknown has " +
                            std::to_string(atol.size()) + " entries, the system has " +
                            std::to_string(n_) + " unknowns",
                        t0);
    }
    std::vector<double> rtol(n_, options_.relativeTolerance);
    bool ownRelative = false;
    for (std::size_t i = 0; i < n_; ++i) {
      if (!own.empty() && own[i].absolute > 0.0) atol[i] = own[i].absolute;
      if (!own.empty() && own[i].relative > 0.0) {
        rtol[i] = own[i].relative;
        ownRelative = true;
      }
      if (!(atol[i] > 0.0) || !std::isfinite(atol[i])) {
        throw SolverError("SolverOptions.absoluteTolerancePerUnknown for '" +
                              system_.unknownName(i) + "' = " + formatNumber(atol[i]) +
                              " is invalid: must be positive",
                          t0);
      }
      // an untested unknown gets a weight of about zero in every norm IDA takes
      if (!controlled.empty() && !controlled[i]) atol[i] = kUntestedTolerance;
    }
    if (ownRelative) {
      // IDA takes one rtol: a state's own one needs the error weights from a function
      callbacks_.relativeTolerances = std::move(rtol);
      callbacks_.absoluteTolerances = std::move(atol);
      check(IDAWFtolerances(ida, errorWeightCallback), "IDAWFtolerances", t0);
    } else {
      // IDA copies the tolerance vector, a scratch vector is enough
      const VectorHandle tolerances(created(N_VClone(y_.get()), "the tolerance vector", t0));
      std::copy(atol.begin(), atol.end(), N_VGetArrayPointer(tolerances.get()));
      check(IDASVtolerances(ida, options_.relativeTolerance, tolerances.get()), "IDASVtolerances",
            t0);
    }
  }
  check(IDASetId(ida, id_.get()), "IDASetId", t0);
  check(IDASetSuppressAlg(ida, options_.suppressAlgebraicErrorTest ? SUNTRUE : SUNFALSE),
        "IDASetSuppressAlg", t0);
  check(IDASetMaxOrd(ida, options_.maxOrder), "IDASetMaxOrd", t0);
  check(IDASetMaxNumSteps(ida, options_.maxStepsPerOutput), "IDASetMaxNumSteps", t0);
  if (options_.maxStep > 0.0) check(IDASetMaxStep(ida, options_.maxStep), "IDASetMaxStep", t0);
  if (options_.initialStep > 0.0) {
    check(IDASetInitStep(ida, options_.initialStep), "IDASetInitStep", t0);
  }
  if (system_.rootCount() > 0) {
    check(IDARootInit(ida, static_cast<int>(system_.rootCount()), rootCallback), "IDARootInit", t0);
  }
}

std::span<double> IdaSession::w() const {
  return {N_VGetArrayPointer(y_.get()), n_};
}

std::span<double> IdaSession::wdot() const {
  return {N_VGetArrayPointer(yp_.get()), n_};
}

void IdaSession::restart(double t, double towardTime, bool consistentValues) {
  void* ida = ida_.get();
  check(IDAReInit(ida, t, y_.get(), yp_.get()), "IDAReInit", t);
  check(IDASetStopTime(ida, options_.endTime), "IDASetStopTime", t);
  if (!consistentValues) return;
  checkSolve(IDACalcIC(ida, IDA_YA_YDP_INIT, towardTime), "IDACalcIC", t);
  check(IDAGetConsistentIC(ida, y_.get(), yp_.get()), "IDAGetConsistentIC", t);
}

void IdaSession::addStatistics(SolverStatistics& total) const {
  void* ida = ida_.get();
  long value = 0;
  // counters restart at every IDAReInit, so each segment is added to the total
  const auto add = [&](int flag, long& field) {
    if (flag == IDA_SUCCESS) field += value;
    value = 0;
  };
  add(IDAGetNumSteps(ida, &value), total.steps);
  add(IDAGetNumResEvals(ida, &value), total.residualEvaluations);
  add(IDAGetNumLinResEvals(ida, &value), total.jacobianResidualEvaluations);
  add(IDAGetNumJacEvals(ida, &value), total.jacobianEvaluations);
  add(IDAGetNumNonlinSolvIters(ida, &value), total.nonlinearIterations);
  add(IDAGetNumErrTestFails(ida, &value), total.errorTestFailures);
  add(IDAGetNumNonlinSolvConvFails(ida, &value), total.nonlinearConvergenceFailures);
  if (system_.rootCount() > 0) add(IDAGetNumGEvals(ida, &value), total.rootFunctionEvaluations);
}

}  // namespace bondsim::dae::detail
