#include "bondsim/coupling/frame_grid.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>

namespace bondsim::coupling {

namespace {

// the shortest text that reads back as `v`, in every locale
std::string number(double v) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, v).ptr;
  return std::string(text, end);
}

}  // namespace

bool onOutputGrid(double t, double h, double end) {
  const double k = t / h;
  return std::abs(k - std::round(k)) <= 1e-9 * std::max(1.0, k) || t == end;
}

double commonGrid(double h, double fps) {
  const double frame = 1.0 / fps;
  // the largest frame / n that divides h
  for (int n = 1; n <= 1000; ++n) {
    const double g = frame / n;
    if (g > h * (1 + 1e-12)) continue;
    const double m = h / g;
    if (std::abs(m - std::round(m)) <= 1e-9 * m) return g;
  }
  throw std::runtime_error("the output interval " + number(h) + " s and the frame interval 1/" +
                           number(fps) +
                           " s have no common grid; choose an output interval that divides it");
}

}  // namespace bondsim::coupling
