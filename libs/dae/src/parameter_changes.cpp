#include "bondsim/dae/parameter_changes.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "bondsim/dae/model_dae.h"

namespace bondsim::dae {

namespace {

std::optional<double> finiteNumber(const std::string& text) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v))
    return std::nullopt;
  return v;
}

}  // namespace

std::optional<ParameterChange> parseParameterChange(const std::string& text, std::string& error) {
  const std::size_t colon = text.find(':');
  const std::size_t eq = colon == std::string::npos ? std::string::npos : text.find('=', colon);
  if (colon == std::string::npos || eq == std::string::npos || eq == colon + 1) {
    error = "expects TIME:NAME=VALUE, got '" + text + "'";
    return std::nullopt;
  }
  const auto time = finiteNumber(text.substr(0, colon));
  if (!time) {
    error = "'" + text + "': the time '" + text.substr(0, colon) + "' is not a number of seconds";
    return std::nullopt;
  }
  const auto value = finiteNumber(text.substr(eq + 1));
  if (!value) {
    error = "'" + text + "': the value '" + text.substr(eq + 1) + "' is not a finite number";
    return std::nullopt;
  }
  return ParameterChange{*time, text.substr(colon + 1, eq - colon - 1), *value};
}

void ParameterSchedule::add(ParameterChange change) {
  const auto at =
      std::upper_bound(queue_.begin(), queue_.end(), change.time,
                       [](double t, const ParameterChange& queued) { return t < queued.time; });
  queue_.insert(at, std::move(change));
}

std::vector<AppliedChange> ParameterSchedule::applyDue(double rowTime, ModelDae& system) {
  std::vector<AppliedChange> applied;
  const double due = rowTime + 1e-9 * std::max(1.0, std::abs(rowTime));
  std::size_t n = 0;
  for (; n < queue_.size() && queue_[n].time <= due; ++n) {
    const ParameterChange& c = queue_[n];
    const std::size_t i = system.liveParameterIndex(c.name);
    const double previous = system.liveParameter(i);
    system.setLiveParameter(i, c.value);
    applied.push_back({rowTime, c.name, c.value, previous});
  }
  queue_.erase(queue_.begin(), queue_.begin() + static_cast<long>(n));
  return applied;
}

}  // namespace bondsim::dae
