#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <span>

#include "bondsim/ipc/pacing_options.h"
#include "bondsim/ipc/pacing_stats.h"
#include "bondsim/ipc/simulator_link.h"

namespace bondsim::ipc {

/// What the solver driver does after FramePacer::atOutput().
enum class PaceAction {
  Continue,  ///< go on integrating
  Stop,      ///< stop the run: the viewer is lost and the policy is stop
};

/// Sends a connected simulator's frames at t_k = k / fps, paced as chosen. The solver driver
/// calls atOutput() at each output time (and should include nextFrameTime() among them).
class FramePacer {
 public:
  /// Paces frames over `link`, which must outlive the pacer; throws std::invalid_argument for a
  /// bad frame rate.
  FramePacer(SimulatorLink& link, const PacingOptions& options);

  /// At output time `t` (s) with the joint values (one per hello joint): if t is the next frame
  /// time (within 1e-9 relative), sends that frame, after waiting for its wall-clock moment
  /// (realtime), and then waits for its reply (both modes, at most the viewer timeout), so
  /// lastReply() answers that frame on return. Frame times stepped over are skipped.
  /// Any time, it takes the replies that have come. Stop once the viewer is lost under the stop
  /// policy. `colour` is the trace colour value sent with the frame (see
  /// SimulatorLink::sendFrame).
  PaceAction atOutput(double t, std::span<const double> jointValues,
                      std::span<const double> colour = {});

  /// The time of the next frame to send, exactly k / fps, s.
  double nextFrameTime() const;
  /// The index k of the next frame to send.
  std::int64_t nextFrameIndex() const { return next_; }
  /// True once the viewer is lost.
  bool viewerLost() const { return link_.viewerLost(); }

  /// Waits (at most the viewer timeout) for the replies still in flight, then returns stats().
  PacingStats finish();
  /// The counts and times so far.
  PacingStats stats() const;

 private:
  using Clock = std::chrono::steady_clock;
  void waitUntil(Clock::time_point target);
  PaceAction afterLoss() const;

  SimulatorLink& link_;
  PacingOptions options_;
  std::int64_t next_ = 0;                       // index of the next frame
  bool started_ = false;                        // the first output has fixed next_
  std::optional<Clock::time_point> wallStart_;  // realtime: when the first frame went out
  double firstFrameTime_ = 0.0;                 // s
  std::uint64_t skipped_ = 0;
  std::uint64_t late_ = 0;    // realtime: frames reached after their wall-clock moment
  double maxLateness_ = 0.0;  // s
};

}  // namespace bondsim::ipc
