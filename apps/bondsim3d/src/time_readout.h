#pragma once

#include <chrono>
#include <deque>
#include <optional>
#include <string>
#include <utility>

namespace bondsim::viewer {

/// The simulated time and the real-time factor of a pipe session, as the status bar shows them:
/// "t = 12.350 s  1.00× real time". The factor is simulated seconds per wall second over the
/// frames of the last second of wall time. No Qt, no clock of its own (the caller passes it).
class TimeReadout {
 public:
  /// the wall clock the read-out is driven with
  using Clock = std::chrono::steady_clock;

  /// a frame at simulated time `time` (s) was shown at wall time `now`
  void frame(double time, Clock::time_point now);
  /// a new session: forgets every frame
  void restart();
  /// the simulated time of the last frame, s; nullopt before the first
  std::optional<double> time() const;
  /// simulated s per wall s over the last second; nullopt before two frames
  std::optional<double> realTimeFactor() const;
  /// "t = 12.350 s  1.00× real time" ("paused" instead of the factor while `paused`); empty
  /// before the first frame; numbers with '.' whatever the locale
  std::string text(bool paused) const;

 private:
  std::deque<std::pair<Clock::time_point, double>> recent_;  // (wall, simulated s)
};

}  // namespace bondsim::viewer
