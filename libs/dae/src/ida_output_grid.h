#pragma once

// the output time grid of a run and the equal-time test

#include <algorithm>
#include <cmath>
#include <limits>

namespace bondsim::dae::detail {

/// The output grid: t0 + k*h for k = 1..count-1, then exactly the end time.
struct OutputGrid {
  double t0;
  double h;
  double end;
  long long count;

  OutputGrid(double start, double interval, double endTime) : t0(start), h(interval), end(endTime) {
    const double slack = 1e-9;
    const auto onGrid = static_cast<long long>(std::floor((end - t0) / h + slack));
    const bool endOnGrid = std::abs(t0 + static_cast<double>(onGrid) * h - end) <= slack * h;
    count = endOnGrid ? onGrid : onGrid + 1;
  }

  double time(long long k) const { return k >= count ? end : t0 + static_cast<double>(k) * h; }
};

/// True if a and b are the same time up to a few rounding errors.
inline bool tooClose(double a, double b) {
  const double scale = std::max({std::abs(a), std::abs(b), 1.0});
  return std::abs(a - b) <= 8.0 * std::numeric_limits<double>::epsilon() * scale;
}

}  // namespace bondsim::dae::detail
