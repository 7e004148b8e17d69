#include "bondsim/render/colour_scale.h"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace bondsim::render {

namespace {

// plasma at 0, 0.28, 0.57 and 0.85 of its length
constexpr std::array<std::array<double, 3>, 4> kStops{
    {{0.050, 0.030, 0.528}, {0.494, 0.012, 0.658}, {0.798, 0.280, 0.470}, {0.973, 0.585, 0.252}}};

}  // namespace

std::string colourTitle(const std::string& channel, const std::string& units) {
  return units.empty() ? channel : channel + " (" + units + ")";
}

std::array<double, 3> colourAt(double fraction) {
  const double f = std::isfinite(fraction) ? std::clamp(fraction, 0.0, 1.0) : 0.0;
  const double x = f * static_cast<double>(kStops.size() - 1);
  const auto i = std::min<std::size_t>(static_cast<std::size_t>(x), kStops.size() - 2);
  const double t = x - static_cast<double>(i);
  std::array<double, 3> rgb{};
  for (int c = 0; c < 3; ++c) rgb[c] = kStops[i][c] + t * (kStops[i + 1][c] - kStops[i][c]);
  return rgb;
}

std::vector<double> tickValues(double min, double max, int count) {
  const int n = std::max(2, count);
  std::vector<double> ticks;
  for (int k = 0; k < n; ++k) ticks.push_back(min + (max - min) * k / (n - 1));
  return ticks;
}

std::string tickText(double value) {
  if (std::abs(value) < 1e-300) return "0";
  char text[32];
  const auto end =
      std::to_chars(text, text + sizeof text, value, std::chars_format::general, 3).ptr;
  return std::string(text, end);
}

}  // namespace bondsim::render
