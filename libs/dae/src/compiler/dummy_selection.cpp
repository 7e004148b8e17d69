#include "dummy_selection.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace bondsim::dae::compiler {

namespace {

using Matrix = std::vector<std::vector<double>>;

// a basis of columns taken greedily in `order`: each joins when independent of those taken
// (Gram-Schmidt at point 0); empty when a forced column is dependent or d are not reached
std::vector<std::size_t> greedy(const Matrix& a, const std::vector<std::size_t>& order,
                                std::size_t forced) {
  const std::size_t d = a.size();
  std::vector<std::vector<double>> basis;
  std::vector<std::size_t> taken;
  for (const std::size_t c : order) {
    if (basis.size() == d) break;
    std::vector<double> v(d);
    double norm0 = 0.0;
    for (std::size_t r = 0; r < d; ++r) {
      v[r] = a[r][c];
      norm0 += v[r] * v[r];
    }
    norm0 = std::sqrt(norm0);
    for (int pass = 0; pass < 2; ++pass) {
      for (const auto& b : basis) {
        const double dot = std::inner_product(b.begin(), b.end(), v.begin(), 0.0);
        for (std::size_t r = 0; r < d; ++r) v[r] -= dot * b[r];
      }
    }
    const double norm = std::sqrt(std::inner_product(v.begin(), v.end(), v.begin(), 0.0));
    const bool independent = norm0 > 0.0 && norm > 1e-8 * norm0;
    if (!independent) {
      if (c < forced) return {};
      continue;
    }
    for (double& x : v) x /= norm;
    basis.push_back(std::move(v));
    taken.push_back(c);
  }
  if (taken.size() != d) return {};
  std::sort(taken.begin(), taken.end());
  return taken;
}

// |det| of the block of `columns`, by elimination with partial pivoting
double determinant(const Matrix& a, const std::vector<std::size_t>& columns) {
  const std::size_t d = columns.size();
  Matrix m(d, std::vector<double>(d));
  for (std::size_t r = 0; r < d; ++r) {
    for (std::size_t j = 0; j < d; ++j) m[r][j] = a[r][columns[j]];
  }
  double det = 1.0;
  for (std::size_t j = 0; j < d; ++j) {
    std::size_t p = j;
    for (std::size_t r = j + 1; r < d; ++r) {
      if (std::abs(m[r][j]) > std::abs(m[p][j])) p = r;
    }
    if (m[p][j] == 0.0) return 0.0;
    std::swap(m[p], m[j]);
    det *= m[j][j];
    for (std::size_t r = j + 1; r < d; ++r) {
      const double f = m[r][j] / m[j][j];
      for (std::size_t k = j; k < d; ++k) m[r][k] -= f * m[j][k];
    }
  }
  return std::abs(det);
}

}  // namespace

std::vector<std::size_t> chooseDummies(const DummyCandidates& candidates) {
  if (candidates.values.empty() || candidates.values[0].empty()) return {};
  const Matrix& start = candidates.values[0];
  const std::size_t columns = start[0].size(), forced = candidates.forced;
  std::vector<std::size_t> free(columns - forced);
  std::iota(free.begin(), free.end(), forced);
  std::vector<std::vector<std::size_t>> orders;
  const auto withForced = [&](std::vector<std::size_t> rest) {
    std::vector<std::size_t> order(forced);
    std::iota(order.begin(), order.end(), 0);
    order.insert(order.end(), rest.begin(), rest.end());
    orders.push_back(std::move(order));
  };
  std::vector<std::size_t> byConstant = free;
  std::stable_partition(byConstant.begin(), byConstant.end(), [&](std::size_t c) {
    return c < candidates.constant.size() && candidates.constant[c];
  });
  withForced(byConstant);
  std::vector<std::size_t> byNorm = free;
  const auto norm = [&](std::size_t c) {
    double s = 0.0;
    for (const auto& row : start) s += row[c] * row[c];
    return s;
  };
  std::stable_sort(byNorm.begin(), byNorm.end(),
                   [&](std::size_t x, std::size_t y) { return norm(x) > norm(y); });
  withForced(byNorm);
  withForced(free);
  withForced(std::vector<std::size_t>(free.rbegin(), free.rend()));
  std::vector<std::size_t> best;
  double bestScore = -1.0, bestLow = 0.0;
  for (const auto& order : orders) {
    const std::vector<std::size_t> chosen = greedy(start, order, forced);
    if (chosen.empty() || chosen == best) continue;
    double low = INFINITY, high = 0.0;
    for (const Matrix& point : candidates.values) {
      const double det = determinant(point, chosen);
      low = std::min(low, det);
      high = std::max(high, det);
    }
    const double score = high > 0.0 ? low / high : 0.0;
    // a steadier determinant first; between equally steady ones the larger (better pivots)
    const bool steadier = score > bestScore + 1e-6;
    const bool asSteady = std::abs(score - bestScore) <= 1e-6;
    if (steadier || (asSteady && low > bestLow)) {
      best = chosen;
      bestScore = score;
      bestLow = low;
    }
  }
  return best;
}

}  // namespace bondsim::dae::compiler
