#pragma once

// integrators of time alone, x' = g(t): known functions of t that IDA never sees, integrated
// to near rounding by adaptive Gauss-Kronrod quadrature from knots laid down as time advances

#include <cstddef>
#include <deque>
#include <functional>
#include <span>
#include <string>
#include <vector>

namespace bondsim::dae::detail {

/// The values x(t) = x(t0) + integral of g from t0 to t of a set of integrators whose rates read
/// t alone. Each query integrates from the nearest knot at or before t (or back from the earliest
/// kept knot), and a query past the last knot adds one there; at most kKeptKnots are kept.
class TimeSignals {
 public:
  /// Evaluates the rates g(t) into out (length size()).
  using Rates = std::function<void(double t, std::span<double> out)>;
  /// Names integrator i in messages, e.g. "Ref.Heading.y".
  using Names = std::function<std::string(std::size_t)>;

  /// Knots kept at once (older ones are dropped; a query before them integrates backwards).
  static constexpr std::size_t kKeptKnots = 256;
  /// Rate evaluations allowed in one query before it fails with a SolverError.
  static constexpr long kQueryBudget = 200000;

  /// Integrators with start values `initial`, their rates and names; starts at t0 = 0.
  TimeSignals(std::vector<double> initial, Rates rates, Names names);

  /// Number of integrators.
  std::size_t size() const { return initial_.size(); }
  /// Forgets every knot and starts again from the start values at t0 [s].
  void reset(double t0);
  /// x(t) into out (length size()). Throws NonfiniteValueError naming the integrator when a
  /// rate is not finite, SolverError when a query spends kQueryBudget evaluations.
  void valuesAt(double t, std::span<double> out);
  /// Rate evaluations so far (since construction).
  long evaluations() const { return evaluations_; }

 private:
  struct Knot {
    double t;
    std::vector<double> x;
  };
  void integrate(double a, double b, std::span<double> x);

  void evaluate(double t, std::span<double> out);

  std::vector<double> initial_;
  Rates rates_;
  Names names_;
  std::deque<Knot> knots_;
  double cachedTime_ = 0.0;
  std::vector<double> cached_;
  bool cacheValid_ = false;
  long evaluations_ = 0;
  long queryEvaluations_ = 0;
  std::size_t unconverged_ = 0;                  // the integrator that failed the last panel test
  std::vector<double> f_;                        // one evaluation of the rates
  std::vector<double> sum_, error_, magnitude_;  // a panel's results
  std::vector<std::pair<double, double>> pending_;  // panels still to integrate
};

}  // namespace bondsim::dae::detail
