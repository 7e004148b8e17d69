#include "quadrature_rule.h"

#include <cmath>

#include "bondsim/dae/nonfinite_check.h"
#include "bondsim/dae/solver_error.h"
#include "number_format.h"

namespace bondsim::dae::detail {

namespace {
// a rate that jumps inside a panel never meets a tolerance shared by length; a panel 2^-20 of
// the step (2e-8 s of a 0.02 s step) bounds such a jump's error to 1e-6 of (jump x step)
constexpr int kMaxDepth = 20;
}  // namespace

QuadratureRule::QuadratureRule(std::size_t size, double rtol, double atol, Names names,
                               QuadratureBudget budget, bool allowNonfinite)
    : size_(size),
      rtol_(rtol),
      atol_(atol),
      names_(std::move(names)),
      budget_(budget),
      allowNonfinite_(allowNonfinite) {}

std::string QuadratureRule::name(std::size_t i) const {
  return names_ ? names_(i) : "q[" + std::to_string(i) + "]";
}

void QuadratureRule::evaluate(const Rates& rates, double t, std::span<double> out) {
  if (evaluations_ >= budget_.perInterval) {
    throw SolverError("quadrature '" + name(unconverged_) + "' did not converge within " +
                          std::to_string(budget_.perInterval) +
                          " rate evaluations over the step from t = " + formatNumber(a_) + " to " +
                          formatNumber(b_) + " s",
                      a_);
  }
  if (total_ >= budget_.total) {
    throw SolverError("the quadratures used up their budget of " + std::to_string(budget_.total) +
                          " rate evaluations by t = " + formatNumber(a_) +
                          " s; the last to miss its tolerance was '" + name(unconverged_) + "'",
                      a_);
  }
  rates(t, out);
  ++evaluations_;
  ++total_;
  for (std::size_t i = 0; i < size_ && !allowNonfinite_; ++i) {
    if (!std::isfinite(out[i])) {
      throw NonfiniteValueError("the rate of quadrature '" + name(i) + "' is " +
                                    formatNumber(out[i]) + " at t = " + formatNumber(t) + " s",
                                t);
    }
  }
}

void QuadratureRule::simpson(const Panel& p, std::vector<double>& out) const {
  const double w = (p.b - p.a) / 6.0;
  out.resize(size_);
  for (std::size_t i = 0; i < size_; ++i) out[i] = w * (p.fa[i] + 4.0 * p.fm[i] + p.fb[i]);
}

long QuadratureRule::integrate(const Rates& rates, double a, double b, std::span<double> q) {
  evaluations_ = 0;
  if (!(b > a)) return 0;
  a_ = a;
  b_ = b;
  Panel p{a, b, std::vector<double>(size_), std::vector<double>(size_), std::vector<double>(size_),
          {}};
  if (!lastRates_.empty() && lastTime_ == a) {
    p.fa = lastRates_;
  } else {
    evaluate(rates, a, p.fa);
  }
  evaluate(rates, 0.5 * (a + b), p.fm);
  evaluate(rates, b, p.fb);
  lastTime_ = b;
  lastRates_ = p.fb;
  simpson(p, p.whole);
  refine(rates, std::move(p), 1.0, 0, q);
  return evaluations_;
}

void QuadratureRule::refine(const Rates& rates, Panel p, double share, int depth,
                            std::span<double> q) {
  // the two halves, each with its own midpoint
  const double m = 0.5 * (p.a + p.b);
  Panel left{p.a, m, p.fa, std::vector<double>(size_), p.fm, {}};
  Panel right{m, p.b, p.fm, std::vector<double>(size_), p.fb, {}};
  evaluate(rates, 0.5 * (p.a + m), left.fm);
  evaluate(rates, 0.5 * (m + p.b), right.fm);
  simpson(left, left.whole);
  simpson(right, right.whole);
  bool converged = true;
  for (std::size_t i = 0; i < size_ && converged; ++i) {
    const double halves = left.whole[i] + right.whole[i];
    const double tolerance = share * (rtol_ * std::abs(q[i] + halves) + atol_);
    // a non-finite rate (allowed) never converges: bisecting it would only spend the budget
    converged = std::abs(halves - p.whole[i]) <= 15.0 * tolerance || !std::isfinite(halves);
    if (!converged) unconverged_ = i;
  }
  if (converged || depth >= kMaxDepth) {
    // Richardson's correction of the two halves
    for (std::size_t i = 0; i < size_; ++i) {
      const double halves = left.whole[i] + right.whole[i];
      q[i] += halves + (halves - p.whole[i]) / 15.0;
    }
    return;
  }
  refine(rates, std::move(left), 0.5 * share, depth + 1, q);
  refine(rates, std::move(right), 0.5 * share, depth + 1, q);
}

}  // namespace bondsim::dae::detail
