// the viewer link's session: hello, binding, frames, bye, and every way a session ends
#include "viewer_session.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "bondsim/ipc/binding.h"
#include "bondsim/ipc/codec.h"
#include "bondsim/ipc/peer.h"
#include "bondsim/ipc/shape_check.h"
#include "link_text.h"

namespace bondsim::ipc {

namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

std::string joined(const std::vector<std::string>& texts) {
  std::string all;
  for (const std::string& t : texts) all += (all.empty() ? "" : "; ") + t;
  return all;
}

}  // namespace

void ViewerLink::Impl::setStatus(ViewerStatus next) {
  if (next == status) return;
  status = std::move(next);
  if (handlers.onStateChange) handlers.onStateChange(status);
}

std::string ViewerLink::Impl::sessionName() const {
  return "model '" + hello.modelName + "' (pid " + std::to_string(hello.pid) + ")";
}

void ViewerLink::Impl::sayBye() {
  try {
    (void)channel.send(encode(Bye{}), options.byeTimeout);
  } catch (const ChannelError&) {
    // the session ends anyway; the simulator then sees a silent viewer
  }
}

// every session end: fresh queues (no waiter left by a dead peer), then the new status
void ViewerLink::Impl::endSession(ViewerState state, std::string text, bool bye) {
  if (bye) sayBye();
  bound = false;
  hello = Hello{};
  report = BindingReport{};
  try {
    channel.reset();
  } catch (const ChannelError& e) {
    setStatus({ViewerState::Error, "", 0,
               text + "; then the channel could not be recreated: " + e.what()});
    throw;
  }
  setStatus({state, "", 0, std::move(text)});
}

void ViewerLink::Impl::protocolError(const std::string& what) {
  endSession(ViewerState::Error, "protocol error from the simulator: " + what, true);
}

void ViewerLink::Impl::refuseVersion(std::uint16_t version) {
  const std::string text = "refused a simulator speaking protocol version " +
                           std::to_string(version) + ": this viewer speaks version " +
                           std::to_string(kProtocolVersion);
  BindingReport refusal{false,
                        {"the viewer speaks protocol version " + std::to_string(kProtocolVersion) +
                         ", the simulator version " + std::to_string(version) +
                         ": use a simulator and viewer of the same release"},
                        {}};
  try {
    (void)channel.send(encodeRefusal(refusal, version), options.byeTimeout);
  } catch (const ChannelError&) {
    // the session ends anyway
  }
  endSession(ViewerState::Error, text, false);
}

void ViewerLink::Impl::simulatorGone() {
  endSession(ViewerState::Idle,
             "the simulator of " + sessionName() + " ended without bye after " +
                 std::to_string(frames) + " frames",
             false);
}

BindingReport ViewerLink::Impl::check(const Hello& h) {
  if (auto problem = peerPidProblem(h.pid)) return {false, {*problem}, {}};
  BindingReport r;
  try {
    r = handlers.bind(h);
  } catch (const std::exception& e) {
    r = {false, {std::string("the viewer could not check the names: ") + e.what()}, {}};
  }
  r.ok = r.ok && r.errors.empty();
  return fitToProtocol(std::move(r));
}

void ViewerLink::Impl::onHello(Hello h) {
  if (bound) {
    if (h == hello) {  // the simulator retried: answer again
      (void)channel.send(encode(report), options.sendTimeout);
      return;
    }
    if (!processAlive(hello.pid)) return simulatorGone();  // the newcomer retries its hello
    return endSession(ViewerState::Error,
                      "a second simulator, model '" + h.modelName + "' (pid " +
                          std::to_string(h.pid) + "), said hello while " + sessionName() +
                          " was connected; give each simulator its own channel",
                      true);
  }
  BindingReport r = check(h);
  if (!channel.send(encode(r), options.sendTimeout)) {
    return endSession(ViewerState::Error, "the binding report could not be sent", false);
  }
  if (!r.ok) {
    // the simulator still reads the report from the queues it holds, even after the reset
    return endSession(ViewerState::Error,
                      "refused model '" + h.modelName + "': " + joined(r.errors), false);
  }
  bound = true;
  hello = std::move(h);
  report = std::move(r);
  frames = 0;
  nextAliveCheck = Clock::now() + options.aliveCheck;
  setStatus({ViewerState::Connected, hello.modelName, hello.pid, ""});
}

void ViewerLink::Impl::onFrame(const Frame& frame) {
  if (!bound) {
    return protocolError("a frame (t = " + detail::secondsText(frame.time) +
                         ") arrived before any hello");
  }
  if (auto why = frameMismatch(hello, frame)) return protocolError(*why);
  Reply reply{frame.time, {}};
  try {
    reply.probes = handlers.onFrame(frame);
  } catch (const std::exception& e) {
    return endSession(ViewerState::Error,
                      "the viewer failed on the frame at t = " + detail::secondsText(frame.time) +
                          ": " + e.what(),
                      true);
  }
  if (auto why = replyMismatch(hello, reply)) {
    return endSession(ViewerState::Error, "the viewer's " + *why, true);
  }
  if (!channel.send(encode(reply), options.sendTimeout)) {
    return endSession(ViewerState::Error,
                      "the simulator of " + sessionName() +
                          " stopped reading replies (queue "
                          "full for " +
                          detail::millisText(options.sendTimeout) + ")",
                      true);
  }
  ++frames;
}

void ViewerLink::Impl::handle(const std::vector<std::byte>& bytes) {
  DecodeResult decoded = decode(bytes);
  if (const auto* error = std::get_if<DecodeError>(&decoded)) {
    // a simulator of another protocol version: refused with a report it can read
    const auto header = peekHeader(bytes);
    if (header && header->version != kProtocolVersion &&
        header->type == static_cast<std::uint16_t>(MessageType::Hello)) {
      return refuseVersion(header->version);
    }
    return protocolError(error->message);
  }
  Message message = std::get<Message>(std::move(decoded));
  if (auto* h = std::get_if<Hello>(&message)) return onHello(std::move(*h));
  if (const auto* f = std::get_if<Frame>(&message)) return onFrame(*f);
  if (std::holds_alternative<Bye>(message)) {
    if (!bound) return;  // e.g. a refused simulator saying goodbye: nothing to end
    return endSession(
        ViewerState::Idle,
        sessionName() + " closed the session after " + std::to_string(frames) + " frames", false);
  }
  protocolError("unexpected " + std::string(typeName(typeOf(message))) + " message");
}

// one receive of at most `wait`; true if a message was handled
bool ViewerLink::Impl::receiveOnce(milliseconds wait) {
  std::optional<std::vector<std::byte>> bytes;
  try {
    bytes = channel.receive(wait);
    if (bytes) handle(*bytes);
  } catch (const ChannelError& e) {
    endSession(ViewerState::Error, std::string("channel failure: ") + e.what(), false);
  } catch (const ProtocolError& e) {
    endSession(ViewerState::Error, std::string("cannot encode the answer: ") + e.what(), true);
  }
  return bytes.has_value();
}

}  // namespace bondsim::ipc
