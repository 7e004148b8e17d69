#include "frame_gate.h"

#include <cmath>
#include <stdexcept>

namespace bondsim::viewer {

namespace {

// a viewer this far behind its schedule starts it afresh instead of rushing to catch up
constexpr std::chrono::milliseconds kMaxLag{250};

}  // namespace

void FrameGate::setPaused(bool paused) {
  if (paused_ == paused) return;
  paused_ = paused;
  steps_ = 0;
  anchorWall_.reset();  // after a pause the schedule starts again at the next frame
  due_.reset();
}

void FrameGate::step() {
  if (!paused_) setPaused(true);
  ++steps_;
}

void FrameGate::setSpeed(double factor) {
  if (!std::isfinite(factor) || factor < 0.0) {
    throw std::invalid_argument("the speed factor must be a finite number >= 0 (0: as sent)");
  }
  speed_ = factor;
  anchorWall_.reset();
  due_.reset();
}

bool FrameGate::mayTake(Clock::time_point now) const {
  if (paused_) return steps_ > 0;
  return !due_ || now >= *due_;
}

void FrameGate::taken(double time, Clock::time_point now) {
  if (paused_ && steps_ > 0) --steps_;
  const std::optional<double> previous = lastTime_;
  lastTime_ = time;
  if (speed_ <= 0.0 || paused_) {
    due_.reset();
    return;
  }
  const auto onSchedule = [&] {
    return *anchorWall_ + std::chrono::round<Clock::duration>(
                              std::chrono::duration<double>((time - anchorTime_) / speed_));
  };
  if (!anchorWall_ || !previous || time < anchorTime_ || now - onSchedule() > kMaxLag) {
    anchorWall_ = now;
    anchorTime_ = time;
  }
  // frames come at a fixed simulated spacing: the next one is due one spacing later
  const double spacing = previous && time > *previous ? time - *previous : 0.0;
  due_ = onSchedule() +
         std::chrono::round<Clock::duration>(std::chrono::duration<double>(spacing / speed_));
}

void FrameGate::restart() {
  anchorWall_.reset();
  lastTime_.reset();
  due_.reset();
}

}  // namespace bondsim::viewer
