#include "time_signals.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "bondsim/dae/nonfinite_check.h"
#include "bondsim/dae/solver_error.h"
#include "number_format.h"

namespace bondsim::dae::detail {

namespace {

// the 15-point Kronrod rule on [-1, 1] and the 7-point Gauss rule on its odd nodes; node 7 is 0
constexpr std::array<double, 8> kNode = {
    0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
    0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
    0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
    0.207784955007898467600689403773245, 0.0};
constexpr std::array<double, 8> kKronrod = {
    0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
    0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
    0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
    0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
constexpr std::array<double, 4> kGauss = {  // on nodes 1, 3, 5 and 7
    0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
    0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

// a panel is accepted when |K15 - G7| is below this share of the integral of |g| over it
constexpr double kRelative = 1e-12;
// a rate that jumps inside a panel never meets a relative test: bisection stops at panels this
// narrow relative to the time (2e-14 s at t = 10 s), bounding the error to jump x width
constexpr double kNarrowest = 2e-15;

}  // namespace

TimeSignals::TimeSignals(std::vector<double> initial, Rates rates, Names names)
    : initial_(std::move(initial)), rates_(std::move(rates)), names_(std::move(names)) {
  for (auto* v : {&f_, &gauss_, &sum_, &error_, &magnitude_, &cached_}) v->resize(size());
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

void TimeSignals::panel(double a, double b, std::span<double> sum, std::span<double> error,
                        std::span<double> magnitude) {
  const std::size_t m = size();
  const double centre = 0.5 * (a + b), half = 0.5 * (b - a);
  std::vector<double>& gauss = gauss_;
  std::fill(gauss.begin(), gauss.end(), 0.0);
  std::fill(sum.begin(), sum.end(), 0.0);
  std::fill(magnitude.begin(), magnitude.end(), 0.0);
  for (std::size_t k = 0; k < kNode.size(); ++k) {
    for (const double side : {-1.0, 1.0}) {
      if (k == 7 && side > 0) break;  // the centre once
      evaluate(centre + side * half * kNode[k], f_);
      for (std::size_t i = 0; i < m; ++i) {
        sum[i] += kKronrod[k] * f_[i];
        magnitude[i] += kKronrod[k] * std::abs(f_[i]);
        if (k % 2 == 1) gauss[i] += kGauss[k / 2] * f_[i];
      }
    }
  }
  for (std::size_t i = 0; i < m; ++i) {
    sum[i] *= half;
    magnitude[i] *= std::abs(half);
    error[i] = std::abs(sum[i] - half * gauss[i]);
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
    panel(l, r, sum, error, magnitude);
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
