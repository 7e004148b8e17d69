#include "bondsim/coupling/reply_delay.h"

#include <algorithm>
#include <cmath>

namespace bondsim::coupling {

double delayInFrames(double rowTime, double replyTime, double fps) {
  if (std::isnan(replyTime)) return std::numeric_limits<double>::quiet_NaN();
  // frame indices, not a difference of times: 0.15 s − 0.1 s at 20 FPS is 1, not 1.0000000000000009
  const double row = rowTime * fps;
  const double delay = row - std::round(replyTime * fps);
  const double whole = std::round(delay);
  return std::abs(delay - whole) <= 1e-9 * std::max(1.0, std::abs(row)) ? whole : delay;
}

void ReplyDelayStats::add(const RowReply& row) {
  if (std::isnan(row.delayFrames)) return;
  ++rows_;
  sum_ += row.delayFrames;
  max_ = std::max(max_, row.delayFrames);
}

}  // namespace bondsim::coupling
