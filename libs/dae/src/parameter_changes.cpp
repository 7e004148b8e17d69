#include "bondsim/dae/parameter_changes.h"

#include <algorithm>
#include <cmath>

#include "bondsim/dae/model_dae.h"

namespace bondsim::dae {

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
