// SimulatorLink::connect: open, hello, binding report (with retries on replaced queues)
#include <unistd.h>

#include <algorithm>
#include <optional>
#include <utility>

#include "bondsim/ipc/channel_name.h"
#include "bondsim/ipc/codec.h"
#include "link_text.h"
#include "queue_access.h"
#include "simulator_session.h"

namespace bondsim::ipc {

using detail::Clock;
using detail::until;
using std::chrono::milliseconds;

namespace {

// while waiting for the binding report, how often to look for replaced queues
constexpr milliseconds kReplacedCheck{20};

// the viewer's answer to one hello: its report, nullopt for a stale reply or bye left in the
// queue by another simulator's session (it is skipped), or an exception
std::optional<BindingReport> reportFrom(const std::vector<std::byte>& bytes,
                                        const std::string& name) {
  const std::string viewer = "the viewer on channel '" + name + "'";
  DecodeResult decoded = decode(bytes);
  if (const auto* error = std::get_if<DecodeError>(&decoded)) {
    throw LinkError(viewer + " sent a bad message: " + error->message);
  }
  const Message& message = std::get<Message>(decoded);
  if (const auto* report = std::get_if<BindingReport>(&message)) return *report;
  // a reply or a bye meant for the simulator of the session the viewer is ending (it shares the
  // queue): skipped; the viewer then replaces its queues and we say hello again
  if (std::holds_alternative<Reply>(message) || std::holds_alternative<Bye>(message)) {
    return std::nullopt;
  }
  throw LinkError(viewer + " answered the hello with a " + std::string(typeName(typeOf(message))) +
                  " message");
}

}  // namespace

SimulatorLink SimulatorLink::connect(std::string_view channelName, Hello hello,
                                     std::chrono::milliseconds timeout,
                                     const SimulatorLinkOptions& options) {
  const std::string name(channelName);
  if (hello.pid == 0) hello.pid = static_cast<std::int32_t>(::getpid());
  std::vector<std::byte> helloBytes;
  try {
    helloBytes = encode(hello);
  } catch (const ProtocolError& e) {
    throw LinkError(std::string("cannot send the hello: ") + e.what());
  }
  const auto deadline = Clock::now() + timeout;
  const std::string toViewer = queueNames(name).toOwner;
  std::uint64_t opened = 0;  // identity of the queue our hello went into
  try {
    // (re)open and say hello; the identity read before and after tells whether the viewer
    // replaced its queues meanwhile (then the ones just opened are already orphaned)
    auto open = [&] {
      while (true) {
        const std::uint64_t before = detail::queueIdentity(toViewer);
        Channel channel = Channel::openClient(name, until(deadline));
        opened = detail::queueIdentity(toViewer);
        if (opened == before && opened != 0) {
          if (!channel.send(helloBytes, until(deadline))) {
            throw LinkError("the viewer on channel '" + name + "' takes no messages (queue full)");
          }
          return channel;
        }
        if (Clock::now() >= deadline) break;
      }
      throw LinkError("the viewer on channel '" + name + "' kept replacing its queues");
    };
    Channel channel = open();
    auto attemptEnd = Clock::now() + options.helloRetry;
    while (true) {
      // short slices: a viewer that resets its queues (ending its last session) drops our
      // hello, and we notice the new queues at once rather than after helloRetry
      const auto slice = std::min({deadline, attemptEnd, Clock::now() + kReplacedCheck});
      auto bytes = channel.receive(until(slice));
      const bool replaced = !bytes && detail::queueIdentity(toViewer) != opened;
      if (replaced) bytes = channel.receive(milliseconds(0));  // a report sent just before
      std::optional<BindingReport> answer;
      if (bytes) answer = reportFrom(*bytes, name);
      if (answer) {
        BindingReport report = std::move(*answer);
        if (!report.ok) throw BindingRefused(name, hello.modelName, std::move(report));
        return SimulatorLink(std::make_unique<Impl>(std::move(channel), name, std::move(hello),
                                                    std::move(report), options));
      }
      const auto now = Clock::now();
      if (now >= deadline) {
        throw LinkError("no binding report from the viewer on channel '" + name + "' within " +
                        detail::millisText(timeout));
      }
      if (replaced || now >= attemptEnd) {
        channel = open();
        attemptEnd = Clock::now() + options.helloRetry;
      }
    }
  } catch (const ChannelError& e) {
    throw LinkError(e.what());
  }
}

}  // namespace bondsim::ipc
