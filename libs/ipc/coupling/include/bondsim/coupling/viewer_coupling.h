#pragma once

#include <chrono>
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "bondsim/bondgraph/model.h"
#include "bondsim/coupling/reply_delay.h"
#include "bondsim/coupling/viewer_binding.h"
#include "bondsim/dae/compiled_model.h"
#include "bondsim/dae/simulation.h"
#include "bondsim/ipc/pacing.h"
#include "bondsim/ipc/simulator_link.h"

namespace bondsim::dae {
class ModelDae;
}

namespace bondsim::coupling {

/// How a run connects to a viewer.
struct CouplingOptions {
  std::string channel;                              ///< pipe name; "" = ipc::defaultChannelName()
  ipc::PacingOptions pacing;                        ///< frame rate, realtime or fast, on loss
  std::chrono::milliseconds connectTimeout{10000};  ///< wait this long for a viewer's answer
  /// A frame unanswered this long means the viewer is gone (SimulatorLinkOptions::viewerTimeout).
  std::chrono::milliseconds viewerTimeout{750};
  std::function<void(const std::string&)> onLost;  ///< called once with the reason, or empty
  /// Polled (every 0.2 s) while no viewer serves the channel yet; true ends the wait with
  /// ConnectCancelled. Empty: one wait of connectTimeout.
  std::function<bool()> cancelled;
};

/// The wait for a viewer was cancelled (CouplingOptions::cancelled returned true).
class ConnectCancelled : public std::runtime_error {
 public:
  /// "stopped while waiting for a viewer on pipe '<channel>'"
  explicit ConnectCancelled(const std::string& channel);
};

/// One run of a compiled model driving a viewer: binds the model's top-level ipc block, connects
/// over libs/ipc, sends a frame at every frame time k / fps, waits for its reply (realtime and
/// fast alike) and copies it into the ipc block's outputs at once (sample and hold: the rows
/// after t_k hold the reply to frame k, so the row at t_(k+1) lags it by one frame, never more).
/// The solver must output on solverInterval() so that every frame time is an output time.
class ViewerCoupling {
 public:
  /// Binds and connects. Throws std::runtime_error naming the ipc block when its properties do
  /// not fit, ipc::BindingRefused when the viewer refuses the names, ipc::LinkError when no
  /// viewer answers within the timeout, ConnectCancelled when cancelled while waiting (and
  /// std::invalid_argument for a bad frame rate).
  ViewerCoupling(const bondgraph::Model& model, const dae::CompiledModel& compiled,
                 const CouplingOptions& options);
  /// Says bye if the link is still open.
  ~ViewerCoupling();
  /// Not copyable: it owns the link.
  ViewerCoupling(const ViewerCoupling&) = delete;
  /// Not copyable: it owns the link.
  ViewerCoupling& operator=(const ViewerCoupling&) = delete;

  /// The output interval the solver must use for output interval `h` (s): both grids in one.
  double solverInterval(double h) const;
  /// At each solver output row: sends the frame when due and sets the ipc outputs of `system`
  /// from a new reply. False when the run must stop (viewer lost under the stop policy).
  bool atRow(const dae::OutputRow& row, dae::ModelDae& system);
  /// The reply the last row given to atRow() held, with its delay in frames (rowReply().rowTime
  /// is that row's time; NaN delay before the first reply).
  const RowReply& rowReply() const { return rowReply_; }
  /// The mean and largest delay over every row given to atRow() so far.
  const ReplyDelayStats& delayStats() const { return delays_; }
  /// Waits for the replies still in flight, sends bye and closes the link; returns the counts.
  /// Safe to call twice (the second call returns the same counts).
  ipc::PacingStats finish();

  /// The channel actually used.
  const std::string& channel() const { return channel_; }
  /// The link (its binding report, reply history, lost state).
  const ipc::SimulatorLink& link() const { return *link_; }
  /// The binding of the model's ipc block.
  const ViewerBinding& binding() const { return binding_; }
  /// True once the viewer is lost.
  bool viewerLost() const { return link_->viewerLost(); }

 private:
  ViewerBinding binding_;
  std::string channel_;
  std::unique_ptr<ipc::SimulatorLink> link_;
  std::unique_ptr<ipc::FramePacer> pacer_;
  ipc::PacingOptions pacing_;
  std::vector<double> joints_;  // joint values of the frame being sent, rad or m
  double appliedReply_ = std::numeric_limits<double>::quiet_NaN();  // reply in the model, s
  std::vector<double> held_;  // the ipc output values of that reply, binding_.probes order
  RowReply rowReply_;
  ReplyDelayStats delays_;
  bool finished_ = false;
  ipc::PacingStats stats_;
};

}  // namespace bondsim::coupling
