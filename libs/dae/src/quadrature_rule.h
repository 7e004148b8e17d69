#pragma once

// adaptive Simpson integration of a vector of rates over one interval, for quadratures whose
// rates may jump inside a solver step

#include <functional>
#include <span>
#include <string>
#include <vector>

namespace bondsim::dae::detail {

/// Bounds on the rate evaluations of one QuadratureRule [evaluations].
struct QuadratureBudget {
  long perInterval = 20000;  ///< in one integrate() call (a jump costs about 2 x 2 x 21)
  long total = 10000000;     ///< in all its calls together
};

/// Integrates rates(t) over [a, b] into running sums, bisecting until each component's
/// estimated error is below rtol*|q| + atol (or the depth limit is reached). Throws
/// SolverError naming the quadrature when a rate is not finite or a budget is spent.
class QuadratureRule {
 public:
  /// Evaluates the rates at t into out (length size).
  using Rates = std::function<void(double t, std::span<double> out)>;

  /// Names quadrature i in messages, e.g. "Position.y".
  using Names = std::function<std::string(std::size_t)>;

  /// A rule for `size` quadratures with the run's tolerances, their names and budget. With
  /// `allowNonfinite` a NaN or infinite rate is integrated as it is, without bisecting.
  QuadratureRule(std::size_t size, double rtol, double atol, Names names = {},
                 QuadratureBudget budget = {}, bool allowNonfinite = false);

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
  void evaluate(const Rates& rates, double t, std::span<double> out);
  std::string name(std::size_t i) const;

  std::size_t size_;
  double rtol_, atol_;
  Names names_;
  QuadratureBudget budget_;
  bool allowNonfinite_;
  long evaluations_ = 0;           // in this interval
  long total_ = 0;                 // in all intervals
  double a_ = 0.0, b_ = 0.0;       // this interval [s]
  std::size_t unconverged_ = 0;    // the quadrature that failed the last error test
  double lastTime_ = 0.0;          // b of the last interval [s]
  std::vector<double> lastRates_;  // the rates there (empty before the first interval)
};

}  // namespace bondsim::dae::detail
