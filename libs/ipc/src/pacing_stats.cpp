#include "bondsim/ipc/pacing_stats.h"

#include <algorithm>
#include <cmath>

#include "link_text.h"

namespace bondsim::ipc {

double quantile(std::vector<double> samples, double q) {
  if (samples.empty()) return 0.0;
  std::sort(samples.begin(), samples.end());
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(samples.size())));
  return samples[std::min(samples.size() - 1, rank == 0 ? 0 : rank - 1)];
}

std::string summary(const PacingStats& stats) {
  std::string line =
      std::to_string(stats.framesSent) + " frames sent, " + std::to_string(stats.repliesReceived) +
      " replies, " + std::to_string(stats.framesSkipped) + " skipped; round trip median " +
      detail::fixedText(stats.medianRoundTrip * 1e6, 1) + " µs, p99 " +
      detail::fixedText(stats.p99RoundTrip * 1e6, 1) + " µs; max lateness " +
      detail::fixedText(stats.maxLateness * 1e3, 1) + " ms, " + std::to_string(stats.framesLate) +
      (stats.framesLate == 1 ? " frame late" : " frames late");
  if (stats.viewerLost) line += "; viewer lost: " + stats.lostReason;
  return line;
}

}  // namespace bondsim::ipc
