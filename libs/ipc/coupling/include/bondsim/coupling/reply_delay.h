#pragma once

#include <cstdint>
#include <limits>
#include <vector>

namespace bondsim::coupling {

/// The viewer reply that one output row's ipc outputs hold (sample and hold): the row's values
/// were computed with it, so its lag is measured from its time stamp to the row.
struct RowReply {
  double rowTime = 0.0;  ///< the row's time, s
  /// Frame time of the reply the row holds (the frame it answers), s; NaN before the first.
  double replyTime = std::numeric_limits<double>::quiet_NaN();
  /// (rowTime − replyTime) · fps, frames (whole at frame times); NaN before the first reply.
  double delayFrames = std::numeric_limits<double>::quiet_NaN();
  /// The held ipc output values (ViewerBinding::probes order: probe coordinates in m, time
  /// stamps in s); empty before the first reply.
  std::vector<double> values;
};

/// How many frames a reply to the frame at `replyTime` (s, exactly k / fps) lags a row at
/// `rowTime` (s): (rowTime − replyTime) · fps, made whole when within 1e-9 of a whole number.
double delayInFrames(double rowTime, double replyTime, double fps);

/// The mean and largest delay over the rows that held a reply.
class ReplyDelayStats {
 public:
  /// Counts `row` if it holds a reply (its delay is not NaN).
  void add(const RowReply& row);
  /// Rows that held a reply.
  std::uint64_t rows() const { return rows_; }
  /// Their mean delay, frames (0 without rows).
  double meanFrames() const { return rows_ == 0 ? 0.0 : sum_ / static_cast<double>(rows_); }
  /// Their largest delay, frames (0 without rows).
  double maxFrames() const { return max_; }

 private:
  std::uint64_t rows_ = 0;
  double sum_ = 0.0;  // frames
  double max_ = 0.0;  // frames
};

}  // namespace bondsim::coupling
