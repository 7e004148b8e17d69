// closed-form responses of the second-order systems the example models make
#pragma once

#include <cmath>

namespace bondsim::testing {

/// Step response x(t) of m x'' + b x' + k x = F for t >= t0, x = x' = 0 before
/// (underdamped: b^2 < 4 k m).
inline double stepResponse(double m, double b, double k, double F, double t0, double t) {
  if (t < t0) return 0.0;
  const double tau = t - t0, w0 = std::sqrt(k / m), zeta = b / (2.0 * std::sqrt(k * m));
  const double wd = w0 * std::sqrt(1.0 - zeta * zeta);
  return F / k *
         (1.0 -
          std::exp(-zeta * w0 * tau) *
              (std::cos(wd * tau) + zeta / std::sqrt(1.0 - zeta * zeta) * std::sin(wd * tau)));
}

/// Response x(t) of m x'' + b x' + k x = F sin(w t), x(0) = x'(0) = 0 (underdamped).
inline double sineResponse(double m, double b, double k, double F, double w, double t) {
  const double D = (k - m * w * w) * (k - m * w * w) + (b * w) * (b * w);
  const double A = F * (k - m * w * w) / D, B = -F * b * w / D;
  const double s = b / (2.0 * m), wd = std::sqrt(k / m - s * s);
  const double c1 = -B, c2 = (s * c1 - A * w) / wd;
  return A * std::sin(w * t) + B * std::cos(w * t) +
         std::exp(-s * t) * (c1 * std::cos(wd * t) + c2 * std::sin(wd * t));
}

}  // namespace bondsim::testing
