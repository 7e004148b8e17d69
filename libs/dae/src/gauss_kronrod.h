#pragma once

// Gauss-Kronrod panels: one Kronrod sum over [a, b] with its embedded Gauss sum as the error
// estimate (the integrators of time alone)

#include <functional>
#include <span>
#include <vector>

namespace bondsim::dae::detail {

/// A Gauss-Kronrod pair on [-1, 1]: the Kronrod nodes +-x_k from the outermost in, the last one
/// 0 (taken once), the Kronrod weights, and the Gauss weights of the odd-numbered nodes.
struct KronrodRule {
  std::span<const double> nodes;    ///< x_0 > x_1 > ... > x_last = 0
  std::span<const double> kronrod;  ///< one weight a node
  std::span<const double> gauss;    ///< one weight per odd node (k = 1, 3, ...)
};

/// 15 Kronrod points around the 7-point Gauss rule: exact for polynomials of degree 22 (13).
extern const KronrodRule kKronrod15;

/// Per component of f over [a, b]: the Kronrod integral (sum), the error estimate |K - G|
/// (error) and the Kronrod integral of |f| (magnitude), from 2 x nodes - 1 calls of
/// f(t, out); out, sum, error and magnitude have f's length, `scratch` holds f's values.
void kronrodPanel(const KronrodRule& rule, const std::function<void(double, std::span<double>)>& f,
                  double a, double b, std::span<double> sum, std::span<double> error,
                  std::span<double> magnitude, std::vector<double>& scratch);

}  // namespace bondsim::dae::detail
