#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace bondsim::ipc {

/// What a paced run did with its frames.
struct PacingStats {
  std::uint64_t framesSent = 0;       ///< frames handed to the viewer
  std::uint64_t repliesReceived = 0;  ///< replies taken back
  std::uint64_t framesSkipped = 0;    ///< frame times the driver stepped over without output
  double medianRoundTrip = 0.0;       ///< send-to-reply, median, s (0 without replies)
  double p99RoundTrip = 0.0;          ///< send-to-reply, 99th percentile, s
  double maxLateness = 0.0;           ///< realtime: latest send after its wall-clock target, s
  /// Realtime: frames the run reached after their wall-clock moment (the solver, or the wait for
  /// the previous frame's reply, took longer than the frame interval); 0 in fast pacing.
  std::uint64_t framesLate = 0;
  bool viewerLost = false;  ///< the viewer disappeared during the run
  std::string lostReason;   ///< why, when viewerLost
};

/// The nearest-rank `q`-quantile (0 < q <= 1) of `samples`; 0 for none.
double quantile(std::vector<double> samples, double q);

/// One line for a log: "200 frames sent, 200 replies, 0 skipped; round trip median 31.2 µs,
/// p99 80.0 µs; max lateness 0.4 ms, 0 frames late" (plus "; viewer lost: <reason>").
std::string summary(const PacingStats& stats);

}  // namespace bondsim::ipc
