#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "bondsim/ipc/link_error.h"
#include "bondsim/ipc/message.h"

namespace bondsim::ipc {

/// Tuning of a simulator link.
struct SimulatorLinkOptions {
  /// A frame left unanswered this long means the viewer is gone (the protocol carries no
  /// viewer pid, so silence is the only sign of a killed viewer). Keep it under 1 s.
  std::chrono::milliseconds viewerTimeout{750};
  /// Without a binding report for this long, reopen the channel and say hello again. (A hello
  /// that went into queues the viewer was just replacing is resent at once, within 20 ms: the
  /// link watches the queue's identity while it waits. This is the fallback.)
  std::chrono::milliseconds helloRetry{1000};
  /// Frames sent but not yet answered, at most; below the queue capacity (64 by default).
  std::size_t maxFramesInFlight = 32;
};

/// How awaitReply() ended.
enum class ReplyWait {
  Received,         ///< one reply arrived; lastReply() holds it
  Pending,          ///< the timeout passed with frames still unanswered
  NoneOutstanding,  ///< every frame sent is answered; nothing to wait for
  ViewerLost,       ///< the viewer is gone (now or before); see lostReason()
};

/// The simulator's end of the live coupling: a connected, bound session with one viewer.
/// Replies are sample-and-hold: lastReply() keeps the newest one. When the viewer disappears
/// (bye, silence beyond viewerTimeout, a poisoned channel, a protocol error) the link turns
/// lost, calls the lost handler once, and never sends again. One thread uses it at a time.
class SimulatorLink {
 public:
  /// Opens channel `channelName`, sends `hello` (pid 0 is replaced by this process's pid) and
  /// waits up to `timeout` in all for the binding report. Throws BindingRefused with the
  /// viewer's errors if it refuses, LinkError if no viewer answers in time.
  static SimulatorLink connect(std::string_view channelName, Hello hello,
                               std::chrono::milliseconds timeout,
                               const SimulatorLinkOptions& options = {});
  /// Says bye if still connected.
  ~SimulatorLink();
  /// Moves the link (the moved-from object must only be destroyed).
  SimulatorLink(SimulatorLink&& other) noexcept;
  /// Moves the link (the moved-from object must only be destroyed).
  SimulatorLink& operator=(SimulatorLink&& other) noexcept;

  /// Sends the joint values at time `time` (s), one per hello joint. If maxFramesInFlight are
  /// unanswered it first waits for the oldest reply. False if the viewer is lost. Throws
  /// LinkError if the value count differs from the hello's joints, `colour` (the trace colour
  /// value, in the hello colour channel's units) is not one value with a colour channel and none
  /// without, or the link is closed.
  bool sendFrame(double time, std::span<const double> jointValues,
                 std::span<const double> colour = {});

  /// Waits up to `timeout` for the next reply (0 = just look). Declares the viewer lost once
  /// the oldest unanswered frame is viewerTimeout old.
  ReplyWait awaitReply(std::chrono::milliseconds timeout);

  /// The newest reply received (time and probe points), if any: sample-and-hold.
  const std::optional<Reply>& lastReply() const;

  /// Sends bye (if connected) and closes; later sends throw. Safe to call twice.
  void close();

  /// Calls `handler(reason)` once, when the viewer is found lost.
  void setLostHandler(std::function<void(const std::string&)> handler);
  /// True once the viewer is lost.
  bool viewerLost() const;
  /// Why the viewer is considered lost, e.g. "the viewer ended the session"; empty if not.
  const std::string& lostReason() const;
  /// The binding report the viewer sent (ok; warnings may be present).
  const BindingReport& bindingReport() const;
  /// The hello sent, with the pid filled in.
  const Hello& hello() const;
  /// Frames sent so far.
  std::uint64_t framesSent() const;
  /// Replies received so far.
  std::uint64_t repliesReceived() const;
  /// Frames sent but not answered yet.
  std::size_t framesInFlight() const;
  /// Send-to-reply time of every reply received, in order, s.
  const std::vector<double>& roundTrips() const;

 private:
  struct Impl;
  explicit SimulatorLink(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace bondsim::ipc
