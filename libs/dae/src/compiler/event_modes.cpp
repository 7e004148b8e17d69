#include "event_modes.h"

#include <algorithm>
#include <cmath>

namespace bondsim::dae::compiler {

double switchMode(EventKind kind, double g) {
  switch (kind) {
    case EventKind::Sign:
      return g > 0.0 ? 1.0 : (g < 0.0 ? -1.0 : 0.0);
    case EventKind::Less:
      return g < 0.0 ? 1.0 : 0.0;
    case EventKind::LessEqual:
      return g <= 0.0 ? 1.0 : 0.0;
    case EventKind::Greater:
      return g > 0.0 ? 1.0 : 0.0;
    case EventKind::GreaterEqual:
      return g >= 0.0 ? 1.0 : 0.0;
    default:
      return 0.0;
  }
}

double boundaryTolerance(double a, double b) {
  return 1e-12 * std::max({1.0, std::abs(a), std::abs(b)});
}

double rootReach(double a, double b) {
  return 1e-6 * std::max({1.0, std::abs(a), std::abs(b)});
}

double stickingBand(double a, double b) {
  return 1e3 * boundaryTolerance(a, b);
}

double rightLimitMode(const CompiledEvent& ev, double a, double b, double aDot, double bDot,
                      double band, bool& sticks) {
  const bool sign = ev.kind == EventKind::Sign;
  const double g = sign ? a : a - b;
  const double gDot = sign ? aDot : aDot - bDot;
  sticks = false;
  if (std::abs(g) > std::max(band, boundaryTolerance(a, b))) return switchMode(ev.kind, g);
  // on the boundary: the side g moves to, judged against the rounding noise of the rates
  const double rateNoise = 1e-6 * std::max({1.0, std::abs(a), std::abs(b)});
  if (std::abs(gDot) > rateNoise) return switchMode(ev.kind, gDot);
  sticks = true;
  return switchMode(ev.kind, 0.0);
}

double rightLimitSector(const CompiledEvent& ev, double a, double b, double aDot, double bDot) {
  if (ev.kind == EventKind::Floor) {
    const double k = std::round(a);
    if (std::abs(a - k) > boundaryTolerance(a, 0.0)) return std::floor(a);
    return aDot < 0.0 ? k - 1.0 : k;
  }
  if (b == 0.0) return 0.0;
  const double q = a / b;
  const double k = std::round(q);
  if (k == 0.0 || std::abs(q - k) > boundaryTolerance(q, 0.0)) return std::trunc(q);
  // q on a sector bound: the sector of the side q moves to (C fmod: k = trunc(q))
  const double qDot = (aDot * b - a * bDot) / (b * b);
  if (qDot == 0.0) return k;
  return std::trunc(k + (qDot > 0.0 ? 0.5 : -0.5));
}

}  // namespace bondsim::dae::compiler
