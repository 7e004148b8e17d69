#include "algebraic_start.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace bondsim::dae::compiler {

namespace {

// solves a x = b in place (a is m x m, row-major); false when singular
bool solveDense(std::vector<double>& a, std::vector<double>& b, std::size_t m) {
  double scale = 0.0;
  for (double v : a) scale = std::max(scale, std::abs(v));
  if (scale == 0.0) return m == 0;
  for (std::size_t k = 0; k < m; ++k) {
    std::size_t pivot = k;
    for (std::size_t i = k + 1; i < m; ++i) {
      if (std::abs(a[i * m + k]) > std::abs(a[pivot * m + k])) pivot = i;
    }
    if (std::abs(a[pivot * m + k]) <= 1e-12 * scale) return false;
    if (pivot != k) {
      for (std::size_t j = 0; j < m; ++j) std::swap(a[k * m + j], a[pivot * m + j]);
      std::swap(b[k], b[pivot]);
    }
    for (std::size_t i = k + 1; i < m; ++i) {
      const double factor = a[i * m + k] / a[k * m + k];
      if (factor == 0.0) continue;
      for (std::size_t j = k; j < m; ++j) a[i * m + j] -= factor * a[k * m + j];
      b[i] -= factor * b[k];
    }
  }
  for (std::size_t k = m; k-- > 0;) {
    double sum = b[k];
    for (std::size_t j = k + 1; j < m; ++j) sum -= a[k * m + j] * b[j];
    b[k] = sum / a[k * m + k];
  }
  return true;
}

}  // namespace

namespace {

// the algebraic block d f / d y (rows and columns states .. N-1), row-major
void algebraicBlock(const DaeSystem& system, double t, std::size_t states,
                    std::span<const double> w, std::span<const double> wdot,
                    std::vector<double>& values, std::vector<double>& a) {
  const std::size_t n = system.size();
  const std::size_t m = n - states;
  const SparsePattern& pattern = system.jacobianPattern();
  system.jacobian(t, w, wdot, 0.0, values);
  a.assign(m * m, 0.0);
  for (std::size_t col = states; col < n; ++col) {
    for (std::size_t k = pattern.columnStarts()[col]; k < pattern.columnStarts()[col + 1]; ++k) {
      const std::size_t row = pattern.rowIndices()[k];
      if (row >= states) a[(row - states) * m + (col - states)] = values[k];
    }
  }
}

// d F_i / d x'_i for the first `states` rows: the diagonal of dF/dw + cj dF/dw' at cj = 1
// less the one at cj = 0
std::vector<double> rateCoefficients(const DaeSystem& system, double t, std::size_t states,
                                     std::span<const double> w, std::span<const double> wdot,
                                     std::vector<double>& values) {
  const SparsePattern& pattern = system.jacobianPattern();
  std::vector<double> slope(states, 0.0);
  for (const double cj : {1.0, 0.0}) {
    system.jacobian(t, w, wdot, cj, values);
    for (std::size_t col = 0; col < states; ++col) {
      for (std::size_t k = pattern.columnStarts()[col]; k < pattern.columnStarts()[col + 1]; ++k) {
        if (pattern.rowIndices()[k] == col) slope[col] += cj == 1.0 ? values[k] : -values[k];
      }
    }
  }
  return slope;
}

}  // namespace

bool solveAlgebraicStart(const DaeSystem& system, double t, std::size_t states, std::span<double> w,
                         std::span<double> wdot) {
  const std::size_t n = system.size();
  const std::size_t m = n - states;
  if (m > 1000) return false;  // dense: keep the start cheap
  std::vector<double> trial(w.begin(), w.end());
  std::vector<double> rate(n, 0.0);
  std::vector<double> r(n), values(system.jacobianPattern().nonZeros()), a, b;
  // Newton on the algebraic rows, then the states' rates from the differential rows x' - g(w)
  for (int round = 0; round < 3; ++round) {
    bool converged = m == 0;
    for (int iteration = 0; iteration < 25 && !converged; ++iteration) {
      system.residual(t, trial, rate, r);
      double norm = 0.0;
      for (std::size_t i = states; i < n; ++i) norm = std::max(norm, std::abs(r[i]));
      if (!std::isfinite(norm)) return false;
      if (norm <= 1e-12) {
        converged = true;
        break;
      }
      algebraicBlock(system, t, states, trial, rate, values, a);
      b.assign(m, 0.0);
      for (std::size_t i = 0; i < m; ++i) b[i] = -r[states + i];
      if (!solveDense(a, b, m)) return false;
      for (std::size_t i = 0; i < m; ++i) trial[states + i] += b[i];
    }
    if (!converged) return false;
    // each differential row is linear in its own rate, c x' + g(w) (c = +1 or -1 as the rows
    // come out of elimination): one Jacobi step per round, c from dF/dw' on the diagonal
    const std::vector<double> slope = rateCoefficients(system, t, states, trial, rate, values);
    system.residual(t, trial, rate, r);
    for (std::size_t i = 0; i < states; ++i) {
      if (slope[i] != 0.0 && std::isfinite(slope[i])) rate[i] -= r[i] / slope[i];
    }
  }
  // algebraic rates: f_y y' = -(f_x x' + f_t), the right side by central differences in time;
  // by a forward one where a mode's branch ends within the step behind (the right limit at an
  // event), else left at 0
  if (m > 0) {
    const double step = 1e-6 * (1.0 + std::abs(t));
    std::vector<double> ahead(trial), behind(trial), rAhead(n), rBehind(n), rHere(n);
    for (std::size_t i = 0; i < states; ++i) {
      ahead[i] += step * rate[i];
      behind[i] -= step * rate[i];
    }
    system.residual(t + step, ahead, rate, rAhead);
    system.residual(t - step, behind, rate, rBehind);
    const auto finite = [&](const std::vector<double>& v) {
      return std::all_of(v.begin() + static_cast<long>(states), v.end(),
                         [](double x) { return std::isfinite(x); });
    };
    double span = 2 * step;
    if (!finite(rBehind)) {
      system.residual(t, trial, rate, rHere);
      rBehind = rHere;
      span = step;
    }
    if (finite(rAhead) && finite(rBehind)) {
      algebraicBlock(system, t, states, trial, rate, values, a);
      b.assign(m, 0.0);
      for (std::size_t i = 0; i < m; ++i) b[i] = -(rAhead[states + i] - rBehind[states + i]) / span;
      if (solveDense(a, b, m) &&
          std::all_of(b.begin(), b.end(), [](double x) { return std::isfinite(x); })) {
        for (std::size_t i = 0; i < m; ++i) rate[states + i] = b[i];
      }
    }
  }
  std::copy(trial.begin(), trial.end(), w.begin());
  std::copy(rate.begin(), rate.end(), wdot.begin());
  return true;
}

}  // namespace bondsim::dae::compiler
