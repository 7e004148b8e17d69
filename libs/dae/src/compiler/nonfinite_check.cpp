#include "bondsim/dae/nonfinite_check.h"

#include <cmath>

#include "../number_format.h"

namespace bondsim::dae {

namespace {

std::string at(double value, double t) {
  return " is " + detail::formatNumber(value) + " at t = " + detail::formatNumber(t) + " s";
}

}  // namespace

std::optional<std::string> describeNonfinite(const CompiledModel& model, const OutputRow& row,
                                             std::span<const double> w) {
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (std::isfinite(w[i])) continue;
    const std::string& component = model.unknownComponent(i);
    return "state '" + model.unknownName(i) + "'" +
           (component.empty() ? std::string() : " of component '" + component + "'") +
           at(w[i], row.time);
  }
  for (std::size_t i = 0; i < row.channels.size(); ++i) {
    if (!std::isfinite(row.channels[i])) {
      return "channel '" + model.channelNames().at(i) + "'" + at(row.channels[i], row.time);
    }
  }
  for (std::size_t i = 0; i < row.outputs.size(); ++i) {
    if (!std::isfinite(row.outputs[i])) {
      return "output '" + model.outputNames().at(i) + "'" + at(row.outputs[i], row.time);
    }
  }
  return std::nullopt;
}

void stopOnNonfinite(const CompiledModel& model, const OutputRow& row, std::span<const double> w) {
  if (const auto what = describeNonfinite(model, row, w)) {
    throw NonfiniteValueError(*what, row.time);
  }
}

}  // namespace bondsim::dae
