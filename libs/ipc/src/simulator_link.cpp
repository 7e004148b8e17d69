// the public face of SimulatorLink: frames, waiting for replies, accessors
#include "bondsim/ipc/simulator_link.h"

#include <algorithm>
#include <utility>

#include "bondsim/ipc/codec.h"
#include "bondsim/ipc/shape_check.h"
#include "link_text.h"
#include "simulator_session.h"

namespace bondsim::ipc {

using detail::Clock;
using detail::Handled;
using detail::until;
using std::chrono::milliseconds;

SimulatorLink::SimulatorLink(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

SimulatorLink::~SimulatorLink() {
  if (impl_) close();
}

SimulatorLink::SimulatorLink(SimulatorLink&& other) noexcept = default;

SimulatorLink& SimulatorLink::operator=(SimulatorLink&& other) noexcept {
  if (this != &other) {
    SimulatorLink old(std::move(*this));  // says bye on the old session
    impl_ = std::move(other.impl_);
  }
  return *this;
}

bool SimulatorLink::sendFrame(double time, std::span<const double> jointValues,
                              std::span<const double> colour) {
  Impl& s = *impl_;
  s.checkOpen();
  Frame frame{time, std::vector<double>(jointValues.begin(), jointValues.end()),
              std::vector<double>(colour.begin(), colour.end())};
  if (auto why = frameMismatch(s.hello, frame)) throw LinkError(*why);
  if (s.lost) return false;
  while (s.inFlight.size() >= std::max<std::size_t>(1, s.options.maxFramesInFlight)) {
    if (awaitReply(s.options.viewerTimeout) == ReplyWait::ViewerLost) return false;
  }
  try {
    if (!s.channel.send(encode(frame), s.options.viewerTimeout)) {
      s.markLost("the viewer took no frame for " + detail::millisText(s.options.viewerTimeout) +
                     " (queue full)",
                 false);
      return false;
    }
  } catch (const ChannelError& e) {
    s.markLost(std::string("channel failure: ") + e.what(), false);
    return false;
  }
  s.inFlight.push_back({time, Clock::now()});
  ++s.sent;
  return true;
}

ReplyWait SimulatorLink::awaitReply(std::chrono::milliseconds timeout) {
  Impl& s = *impl_;
  s.checkOpen();
  const auto deadline = Clock::now() + timeout;
  while (!s.lost) {
    // with nothing in flight only look, e.g. for the viewer's bye
    const auto lostAt =
        s.inFlight.empty() ? Clock::now() : s.inFlight.front().sentAt + s.options.viewerTimeout;
    try {
      if (auto bytes = s.channel.receive(until(std::min(deadline, lostAt)))) {
        const Handled handled = s.handle(*bytes);
        if (handled == Handled::Reply) return ReplyWait::Received;
        continue;
      }
    } catch (const ChannelError& e) {
      s.markLost(std::string("channel failure: ") + e.what(), false);
      break;
    }
    if (s.inFlight.empty()) return ReplyWait::NoneOutstanding;
    const auto now = Clock::now();
    if (now >= lostAt) {
      s.markLost("no reply from the viewer for " + detail::millisText(s.options.viewerTimeout) +
                     " to the frame at t = " + detail::secondsText(s.inFlight.front().time),
                 true);
      break;
    }
    if (now >= deadline) return ReplyWait::Pending;
  }
  return ReplyWait::ViewerLost;
}

const std::optional<Reply>& SimulatorLink::lastReply() const {
  return impl_->last;
}

void SimulatorLink::close() {
  Impl& s = *impl_;
  if (s.closed) return;
  s.closed = true;
  if (!s.lost) s.sayBye(milliseconds(100));
}

void SimulatorLink::setLostHandler(std::function<void(const std::string&)> handler) {
  impl_->onLost = std::move(handler);
}
bool SimulatorLink::viewerLost() const {
  return impl_->lost;
}
const std::string& SimulatorLink::lostReason() const {
  return impl_->lostReason;
}
const BindingReport& SimulatorLink::bindingReport() const {
  return impl_->report;
}
const Hello& SimulatorLink::hello() const {
  return impl_->hello;
}
std::uint64_t SimulatorLink::framesSent() const {
  return impl_->sent;
}
std::uint64_t SimulatorLink::repliesReceived() const {
  return impl_->replies;
}
std::size_t SimulatorLink::framesInFlight() const {
  return impl_->inFlight.size();
}
const std::vector<double>& SimulatorLink::roundTrips() const {
  return impl_->roundTrips;
}

}  // namespace bondsim::ipc
