#pragma once

// one configured IDA instance for one DaeSystem: set-up, the output loop and root handling

#include <chrono>
#include <span>
#include <string>
#include <vector>

#include "bondsim/dae/ida_solver.h"
#include "ida_callbacks.h"
#include "sundials_handles.h"

namespace bondsim::dae::detail {

/// Returns object, or throws SolverError("could not create <what>") if SUNDIALS returned null.
template <typename T>
T created(T object, const char* what, double t) {
  if (object == nullptr) throw SolverError(std::string("could not create ") + what, t);
  return object;
}

/// Owns every SUNDIALS object of one solver; not copyable, not movable (IDA keeps pointers).
class IdaSession {
 public:
  /// Creates and configures IDA; throws SolverError.
  IdaSession(DaeSystem& system, const SolverOptions& options);
  IdaSession(const IdaSession&) = delete;
  IdaSession& operator=(const IdaSession&) = delete;

  /// One full run from the system's initial values.
  RunResult run(const OutputCallback& output);

  /// The options in use.
  const SolverOptions& options() const { return options_; }

 private:
  void createLinearSolver();
  void configure();
  void restart(double t, double towardTime, bool consistentValues);
  RunResult runStepwise(const OutputCallback& output);
  RunResult finish(RunResult& result, bool running,
                   std::chrono::steady_clock::time_point started) const;
  /// An event at t: a root (found from IDA), a mode due at an output time, or a changed input
  /// (`forceRestart` restarts even when nothing discrete changed); reports the event rows when
  /// asked for.
  RootResponse handleEvent(double t, double tout, RunResult& result, bool root, bool forceRestart,
                           const OutputCallback& output);
  void addStatistics(SolverStatistics& total) const;
  void check(int flag, const char* call, double t);
  void checkSolve(int flag, const char* call, double t);
  void checkLinearSolver(int flag, const char* call, double t);
  [[noreturn]] void fail(const std::string& flagName, const char* call, double t,
                         bool withSuspects);
  std::string describeZeroJacobianLines(double t, std::span<const double> wn,
                                        std::span<const double> wdotn) const;
  std::span<double> w() const;
  std::span<double> wdot() const;

  DaeSystem& system_;
  SolverOptions options_;
  std::size_t n_;
  CallbackContext callbacks_;
  // declaration order = reverse destruction order: IDA is freed before what it uses
  ContextHandle context_;
  VectorHandle y_;
  VectorHandle yp_;
  VectorHandle id_;
  MatrixHandle matrix_;
  LinearSolverHandle linearSolver_;
  IdaMemoryHandle ida_;
  double eventRowTime_ = -1e300;  // the time of the last event rows [s]
};

}  // namespace bondsim::dae::detail
