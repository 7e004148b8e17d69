#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "bondsim/dae/sparse_pattern.h"

namespace bondsim::dae {

/// What the solver does after DaeSystem::onRoot has handled a root.
enum class RootResponse {
  kContinue,      ///< nothing discrete changed: keep integrating
  kReinitialise,  ///< a discrete state or w changed: IDAReInit and recompute consistent values
  kStop,          ///< end the run at the root time
};

/// One unknown's own error tolerances; 0 in a field means the run's (SolverOptions).
struct UnknownTolerance {
  double relative = 0.0;  ///< rtol, dimensionless
  double absolute = 0.0;  ///< atol, in the unknown's units
};

/// A DAE in fully implicit form F(t, w, w') = 0 with N unknowns w and N equations.
///
/// The intended shape is semi-explicit, x' = z and f(x, z, y, t) = 0: the differential unknowns x
/// are the ones whose derivative appears in F; z and y are algebraic. Implementations must be
/// safe to call concurrently from one solver only (no internal threading is assumed).
class DaeSystem {
 public:
  virtual ~DaeSystem() = default;

  /// Number of unknowns N (equal to the number of equations).
  virtual std::size_t size() const = 0;

  /// Per unknown: true if its derivative appears in F (differential), false if algebraic.
  virtual std::vector<bool> differentialMask() const = 0;

  /// Called once at the start of every run, before initialValues(): restore the discrete state.
  virtual void resetDiscreteState() {}

  /// Per unknown: false to leave it out of IDA's error and convergence tests (an output-only
  /// state with a jumping rate); empty (the default) means all are tested.
  virtual std::vector<bool> errorControlMask() const { return {}; }

  /// Per unknown: its own relative and absolute tolerance, where a model asks for a state
  /// integrated more tightly than the run's (0 in a field: the run's); empty (the default) means
  /// the run's for all.
  virtual std::vector<UnknownTolerance> unknownTolerances() const { return {}; }

  /// Number of quadratures q, integrals q' = g(t, w, w') that nothing in F uses (0: none).
  virtual std::size_t quadratureCount() const { return 0; }

  /// Start values of the quadratures (length quadratureCount()).
  virtual void initialQuadratures(std::span<double> q) const;

  /// Their rates g(t, w, w') (length quadratureCount()); may jump, they are integrated apart.
  virtual void quadratureRates(double t, std::span<const double> w, std::span<const double> wdot,
                               std::span<double> rates) const;

  /// The unknowns whose w or w' the quadrature rates read (empty: all of them).
  virtual std::vector<std::size_t> quadratureInputs() const { return {}; }

  /// The quadratures' values at the time of the next output or root call.
  virtual void setQuadratures(std::span<const double> q);

  /// Initial guesses for w and w' at the start time (need not be consistent), each of length N.
  virtual void initialValues(std::span<double> w, std::span<double> wdot) const = 0;

  /// Residual r = F(t, w, w'), each span of length N. Non-finite entries make IDA cut the step.
  virtual void residual(double t, std::span<const double> w, std::span<const double> wdot,
                        std::span<double> r) const = 0;

  /// True if jacobianPattern() and jacobian() are implemented (needed for sparse KLU).
  virtual bool hasAnalyticJacobian() const { return false; }

  /// The fixed union pattern of dF/dw and dF/dw' (N x N, CSC); must be the same object every call.
  virtual const SparsePattern& jacobianPattern() const;

  /// Fills values (pattern order, length nonZeros()) with dF/dw + cj * dF/dw', zeros included.
  virtual void jacobian(double t, std::span<const double> w, std::span<const double> wdot,
                        double cj, std::span<double> values) const;

  /// Human-readable name of unknown i, used in error messages (default "w[i]").
  virtual std::string unknownName(std::size_t i) const;

  /// Human-readable name of equation i, used in error messages (default "F[i]").
  virtual std::string equationName(std::size_t i) const;

  /// Human-readable name of quadrature i, used in error messages (default "q[i]").
  virtual std::string quadratureName(std::size_t i) const;

  /// Number of root functions g (0: no root finding).
  virtual std::size_t rootCount() const { return 0; }

  /// Evaluates the root functions g(t, w, w') into g (length rootCount()).
  virtual void roots(double t, std::span<const double> w, std::span<const double> wdot,
                     std::span<double> g) const;

  /// Called at a root time; found[i] is +1/-1 for a rising/falling root of g_i, 0 otherwise.
  /// May change discrete state and w / w' (e.g. a sector index or a velocity jump).
  virtual RootResponse onRoot(double t, std::span<const int> found, std::span<double> w,
                              std::span<double> wdot);

  /// At an output time t: true if a discrete state is due to change there although no root
  /// reported it (a switching function that sat on zero); the solver then calls onRoot with
  /// every found[i] = 0 and restarts at t before it reports the row. Default: false.
  virtual bool eventDue(double t, std::span<const double> w, std::span<const double> wdot) const;

  /// After an output call: true once if an input the system holds was changed (e.g. a viewer's
  /// reply); the solver then restarts at that output time with consistent values. Default false.
  virtual bool takeInputChange() { return false; }
};

}  // namespace bondsim::dae
