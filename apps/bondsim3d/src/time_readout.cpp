#include "time_readout.h"

#include <charconv>

namespace bondsim::viewer {

namespace {

// the window the real-time factor is measured over
constexpr std::chrono::seconds kWindow{1};

// `v` with `digits` decimals and '.' as the decimal point
std::string fixed(double v, int digits) {
  char buffer[64];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::fixed, digits);
  return std::string(buffer, r.ptr);
}

}  // namespace

void TimeReadout::frame(double time, Clock::time_point now) {
  recent_.emplace_back(now, time);
  // keep the frames of the last window, and always the two newest
  while (recent_.size() > 2 && now - recent_[1].first >= kWindow) recent_.pop_front();
}

void TimeReadout::restart() {
  recent_.clear();
}

std::optional<double> TimeReadout::time() const {
  if (recent_.empty()) return std::nullopt;
  return recent_.back().second;
}

std::optional<double> TimeReadout::realTimeFactor() const {
  if (recent_.size() < 2) return std::nullopt;
  const double wall =
      std::chrono::duration<double>(recent_.back().first - recent_.front().first).count();
  if (wall <= 0.0) return std::nullopt;
  return (recent_.back().second - recent_.front().second) / wall;
}

std::string TimeReadout::text(bool paused) const {
  if (recent_.empty()) return {};
  std::string out = "t = " + fixed(recent_.back().second, 3) + " s";
  if (paused) return out + "  paused";
  if (const auto factor = realTimeFactor()) out += "  " + fixed(*factor, 2) + "\xc3\x97 real time";
  return out;
}

}  // namespace bondsim::viewer
