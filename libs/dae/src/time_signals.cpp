#include "time_signals.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "bondsim/dae/nonfinite_check.h"
#include "bondsim/dae/solver_error.h"
#include "gauss_kronrod.h"
#include "number_format.h"

namespace bondsim::dae::detail {

namespace {

// a panel is accepted when |K15 - G7| is below this share of the integral of |g| over it
constexpr double kRelative = 1e-12;
// a rate that jumps inside a panel never meets a relative test: bisection stops at panels this
// narrow relative to the time (2e-14 s at t = 10 s), bounding the error to jump x width
constexpr double kNarrowest = 2e-15;

}  // namespace

TimeSignals::TimeSignals(std::vector<double> initial, Rates rates, Names names)
    : initial_(std::move(initial)), rates_(std::move(rates)), names_(std::move(names)) {
  for (auto* v : {&f_, &sum_, &error_, &magnitude_, &cached_}) v->resize(size());
  reset(0.0);
}

void TimeSignals::reset(double t0) {
  knots_.clear();
  knots_.push_back({t0, initial_});
  cacheValid_ = false;
}

void TimeSignals::evaluate(double t, std::span<double> out) {
  if (queryEvaluations_ >= kQueryBudget) {
    throw SolverError("the integrator of time alone '" + names_(unconverged_) +
                          "' did not converge within " + std::to_string(kQueryBudget) +
                          " rate evaluations near t = " + formatNumber(t) + " s",
                      t);
  }
  rates_(t, out);
  ++evaluations_;
  ++queryEvaluations_;
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (!std::isfinite(out[i])) {
      throw NonfiniteValueError("the input of integrator '" + names_(i) +
                                    "' (a function of time alone) is " + formatNumber(out[i]) +
                                    " at t = " + formatNumber(t) + " s",
                                t);
    }
  }
}

void TimeSignals::integrate(double a, double b, std::span<double> x) {
  const std::size_t m = size();
  std::vector<double>&sum = sum_, &error = error_, &magnitude = magnitude_;
  // depth first, left to right: the panels' sums add in time order
  auto& pending = pending_;
  pending.assign(1, {a, b});
  while (!pending.empty()) {
    const auto [l, r] = pending.back();
    pending.pop_back();
    kronrodPanel(
        kKronrod15, [this](double t, std::span<double> out) { evaluate(t, out); }, l, r, sum, error,
        magnitude, f_);
    bool accepted = true;
    for (std::size_t i = 0; i < m && accepted; ++i) {
      accepted = error[i] <= kRelative * magnitude[i];
      if (!accepted) unconverged_ = i;
    }
    const double narrowest = kNarrowest * std::max({1.0, std::abs(l), std::abs(r)});
    if (accepted || std::abs(r - l) <= narrowest) {
      for (std::size_t i = 0; i < m; ++i) x[i] += sum[i];
      continue;
    }
    const double mid = 0.5 * (l + r);
    pending.emplace_back(mid, r);
    pending.emplace_back(l, mid);
  }
}

void TimeSignals::valuesAt(double t, std::span<double> out) {
  if (cacheValid_ && t == cachedTime_) {
    std::copy(cached_.begin(), cached_.end(), out.begin());
    return;
  }
  queryEvaluations_ = 0;
  // the last knot at or before t, else the earliest kept one (integrating backwards)
  auto it = std::upper_bound(knots_.begin(), knots_.end(), t,
                             [](double time, const Knot& k) { return time < k.t; });
  const Knot& from = it == knots_.begin() ? *it : *(it - 1);
  std::copy(from.x.begin(), from.x.end(), cached_.begin());
  if (t != from.t) integrate(from.t, t, cached_);
  if (t > knots_.back().t) {
    if (knots_.size() == kKeptKnots) knots_.pop_front();
    knots_.push_back({t, cached_});
  }
  std::copy(cached_.begin(), cached_.end(), out.begin());
  cachedTime_ = t;
  cacheValid_ = true;
}

}  // namespace bondsim::dae::detail
