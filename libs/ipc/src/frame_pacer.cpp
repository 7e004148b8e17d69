#include "bondsim/ipc/frame_pacer.h"

#include <algorithm>
#include <cmath>
#include <thread>

namespace bondsim::ipc {

namespace {

// an output time this close to a frame time is that frame time
double tolerance(double frameTime) {
  return 1e-9 * std::max(1.0, std::abs(frameTime));
}

}  // namespace

FramePacer::FramePacer(SimulatorLink& link, const PacingOptions& options)
    : link_(link), options_(options) {
  validateFps(options.fps);
}

double FramePacer::nextFrameTime() const {
  return frameTime(next_, options_.fps);
}

PaceAction FramePacer::afterLoss() const {
  return options_.onViewerLost == ViewerLossPolicy::Stop ? PaceAction::Stop : PaceAction::Continue;
}

// realtime: sleep until `target`, taking replies meanwhile
void FramePacer::waitUntil(Clock::time_point target) {
  while (Clock::now() < target) {
    if (link_.viewerLost() || link_.framesInFlight() == 0) {
      std::this_thread::sleep_until(target);
      return;
    }
    (void)link_.awaitReply(std::chrono::ceil<std::chrono::milliseconds>(target - Clock::now()));
  }
}

PaceAction FramePacer::atOutput(double t, std::span<const double> jointValues,
                                std::span<const double> colour) {
  if (!started_) {
    // a run starting after 0 begins at its first frame time, nothing skipped
    next_ = std::max<std::int64_t>(0, static_cast<std::int64_t>(std::ceil(t * options_.fps)));
    if (next_ > 0 && std::abs(t - frameTime(next_ - 1, options_.fps)) <=
                         tolerance(frameTime(next_ - 1, options_.fps))) {
      --next_;
    }
    started_ = true;
  }
  while (t > nextFrameTime() + tolerance(nextFrameTime())) {
    ++next_;
    ++skipped_;
  }
  const double frameT = nextFrameTime();
  if (std::abs(t - frameT) > tolerance(frameT)) {
    if (!link_.viewerLost()) (void)link_.awaitReply(std::chrono::milliseconds(0));
    return link_.viewerLost() ? afterLoss() : PaceAction::Continue;
  }
  ++next_;
  if (options_.mode == PacingMode::Realtime) {
    const auto reached = Clock::now();
    if (!wallStart_) {
      wallStart_ = reached;
      firstFrameTime_ = frameT;
    }
    const auto target = *wallStart_ + std::chrono::duration_cast<Clock::duration>(
                                          std::chrono::duration<double>(frameT - firstFrameTime_));
    // reached after its moment: the solver, or the wait for the last reply, took too long
    if (reached > target) ++late_;
    waitUntil(target);
    maxLateness_ =
        std::max(maxLateness_, std::chrono::duration<double>(Clock::now() - target).count());
  }
  if (link_.viewerLost()) return afterLoss();
  if (link_.sendFrame(frameT, jointValues, colour)) {
    // both modes: this frame's reply (or the viewer's loss after the viewer timeout) before the
    // model goes on, so the reply to frame k is held from t_k on: at most one frame of lag.
    // Realtime slips (the next frame is late) rather than the feedback lagging.
    while (link_.framesInFlight() > 0 &&
           link_.awaitReply(std::chrono::milliseconds(1000)) != ReplyWait::ViewerLost) {
    }
  }
  return link_.viewerLost() ? afterLoss() : PaceAction::Continue;
}

PacingStats FramePacer::finish() {
  while (!link_.viewerLost() && link_.framesInFlight() > 0) {
    (void)link_.awaitReply(std::chrono::milliseconds(1000));
  }
  return stats();
}

PacingStats FramePacer::stats() const {
  PacingStats s;
  s.framesSent = link_.framesSent();
  s.repliesReceived = link_.repliesReceived();
  s.framesSkipped = skipped_;
  s.medianRoundTrip = quantile(link_.roundTrips(), 0.5);
  s.p99RoundTrip = quantile(link_.roundTrips(), 0.99);
  s.maxLateness = maxLateness_;
  s.framesLate = late_;
  s.viewerLost = link_.viewerLost();
  s.lostReason = link_.lostReason();
  return s;
}

}  // namespace bondsim::ipc
