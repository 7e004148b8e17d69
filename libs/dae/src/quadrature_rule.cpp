#include "quadrature_rule.h"

#include <cmath>

namespace bondsim::dae::detail {

namespace {
// a rate that jumps inside a panel never meets a tolerance shared by length; a panel 2^-20 of
// the step (2e-8 s of a 0.02 s step) bounds such a jump's error to 1e-6 of (jump x step)
constexpr int kMaxDepth = 20;
}  // namespace

QuadratureRule::QuadratureRule(std::size_t size, double rtol, double atol)
    : size_(size), rtol_(rtol), atol_(atol) {}

void QuadratureRule::simpson(const Panel& p, std::vector<double>& out) const {
  const double w = (p.b - p.a) / 6.0;
  out.resize(size_);
  for (std::size_t i = 0; i < size_; ++i) out[i] = w * (p.fa[i] + 4.0 * p.fm[i] + p.fb[i]);
}

long QuadratureRule::integrate(const Rates& rates, double a, double b, std::span<double> q) {
  evaluations_ = 0;
  if (!(b > a)) return 0;
  Panel p{a, b, std::vector<double>(size_), std::vector<double>(size_), std::vector<double>(size_),
          {}};
  if (!lastRates_.empty() && lastTime_ == a) {
    p.fa = lastRates_;
  } else {
    rates(a, p.fa);
    ++evaluations_;
  }
  rates(0.5 * (a + b), p.fm);
  rates(b, p.fb);
  evaluations_ += 2;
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
  rates(0.5 * (p.a + m), left.fm);
  rates(0.5 * (m + p.b), right.fm);
  evaluations_ += 2;
  simpson(left, left.whole);
  simpson(right, right.whole);
  bool converged = true;
  for (std::size_t i = 0; i < size_ && converged; ++i) {
    const double halves = left.whole[i] + right.whole[i];
    const double tolerance = share * (rtol_ * std::abs(q[i] + halves) + atol_);
    converged = std::abs(halves - p.whole[i]) <= 15.0 * tolerance;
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
