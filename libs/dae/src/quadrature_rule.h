#pragma once

// adaptive Simpson integration of a vector of rates over one interval, for quadratures whose
// rates may jump inside a solver step

#include <functional>
#include <span>
#include <vector>

namespace bondsim::dae::detail {

/// Integrates rates(t) over [a, b] into running sums, bisecting until each component's
/// estimated error is below rtol*|q| + atol (or the depth limit is reached).
class QuadratureRule {
 public:
  /// Evaluates the rates at t into out (length size).
  using Rates = std::function<void(double t, std::span<double> out)>;

  /// A rule for `size` quadratures with the run's tolerances.
  QuadratureRule(std::size_t size, double rtol, double atol);

  /// Adds the integral of rates over [a, b] to q (length size); returns rate evaluations made.
  /// The rates at b are kept: an interval that starts where the last one ended reuses them.
  long integrate(const Rates& rates, double a, double b, std::span<double> q);

 private:
  struct Panel {
    double a, b;
    std::vector<double> fa, fm, fb, whole;
  };
  void simpson(const Panel& p, std::vector<double>& out) const;
  void refine(const Rates& rates, Panel panel, double share, int depth, std::span<double> q);

  std::size_t size_;
  double rtol_, atol_;
  long evaluations_ = 0;
  double lastTime_ = 0.0;          // b of the last interval [s]
  std::vector<double> lastRates_;  // the rates there (empty before the first interval)
};

}  // namespace bondsim::dae::detail
