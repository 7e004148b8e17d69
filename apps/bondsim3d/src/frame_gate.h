#pragma once

#include <chrono>
#include <optional>

namespace bondsim::viewer {

/// The viewer's Pause, Step and speed factor over a pipe session. The simulator waits for the
/// viewer's replies, so the viewer holds a frame (and with it the simulator) by not taking it
/// from the pipe: mayTake() says whether the next frame may be taken now. No Qt, no clock of
/// its own: the caller passes the time, so tests can drive it.
class FrameGate {
 public:
  /// the wall clock the gate is driven with
  using Clock = std::chrono::steady_clock;

  /// holds frames (true) or lets them pass (false); resuming starts the pacing afresh
  void setPaused(bool paused);
  /// true while frames are held
  bool paused() const { return paused_; }
  /// lets exactly one more frame pass while paused (steps add up)
  void step();
  /// frames still to be let through while paused
  int pendingSteps() const { return steps_; }
  /// simulated seconds per wall second the viewer shows; 0 takes frames as they come (the
  /// simulator's own pacing alone); throws std::invalid_argument when negative or not finite
  void setSpeed(double factor);
  /// the speed factor; 0 for "as sent"
  double speed() const { return speed_; }

  /// true when the next frame may be taken from the pipe at wall time `now`
  bool mayTake(Clock::time_point now) const;
  /// a frame at simulated time `time` (s) was taken at `now`: uses up a step, and with a speed
  /// factor fixes when the next one is due (the frame spacing after it, scaled)
  void taken(double time, Clock::time_point now);
  /// when the next frame is due; nullopt when any time will do
  std::optional<Clock::time_point> nextDue() const { return due_; }
  /// a new session: the pacing starts afresh (pause, steps and speed stay)
  void restart();

 private:
  bool paused_ = false;
  int steps_ = 0;
  double speed_ = 0.0;
  std::optional<Clock::time_point> anchorWall_;  // wall time of the anchor frame
  double anchorTime_ = 0.0;                      // s, simulated time of the anchor frame
  std::optional<double> lastTime_;               // s, the last frame taken
  std::optional<Clock::time_point> due_;
};

}  // namespace bondsim::viewer
