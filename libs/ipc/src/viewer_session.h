#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "bondsim/ipc/channel.h"
#include "bondsim/ipc/viewer_link.h"

namespace bondsim::ipc {

/// The state of a viewer link and its message handling (private to libs/ipc).
struct ViewerLink::Impl {
  Channel channel;
  ViewerHandlers handlers;
  ViewerLinkOptions options;
  ViewerStatus status;
  bool bound = false;
  Hello hello;           // of the bound session
  BindingReport report;  // sent for it, resent on a repeated hello
  std::uint64_t frames = 0;
  std::chrono::steady_clock::time_point nextAliveCheck;

  Impl(Channel c, ViewerHandlers h, const ViewerLinkOptions& o)
      : channel(std::move(c)), handlers(std::move(h)), options(o) {}
  /// sets the status; calls onStateChange if it changed
  void setStatus(ViewerStatus next);
  /// "model 'm' (pid N)" of the bound session
  std::string sessionName() const;
  /// tells the simulator we end the session; a failure is ignored
  void sayBye();
  /// every session end: optional bye, fresh queues (no waiter left by a dead peer), new status
  void endSession(ViewerState state, std::string text, bool bye);
  /// a message the simulator should not have sent: error status, bye, reset
  void protocolError(const std::string& what);
  /// a hello of another protocol version: a report the simulator can read, error status, reset
  void refuseVersion(std::uint16_t version);
  /// the bound simulator's process is gone: idle status, reset
  void simulatorGone();
  /// the binding report for a hello: pid alive, the binder's verdict, fitted to the protocol
  BindingReport check(const Hello& h);
  /// binds a new simulator, answers a repeated hello, or ends on a second simulator
  void onHello(Hello h);
  /// poses one frame through onFrame and replies
  void onFrame(const Frame& frame);
  /// decodes and dispatches one message from the simulator
  void handle(const std::vector<std::byte>& bytes);
  /// one receive of at most `wait`; true if a message was handled
  bool receiveOnce(std::chrono::milliseconds wait);
};

}  // namespace bondsim::ipc
