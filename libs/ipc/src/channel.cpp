#include "bondsim/ipc/channel.h"

#include <algorithm>
#include <string>
#include <thread>

#include "bondsim/ipc/channel_name.h"
#include "channel_owner.h"
#include "queue_access.h"

namespace bondsim::ipc {

namespace {

constexpr std::size_t kLargestMessageAllowed = 16u * 1024u * 1024u;
constexpr std::size_t kLargestCapacityAllowed = 4096;
// a slot claimed and left unfilled this long means its writer died or stopped mid-message
constexpr std::chrono::milliseconds kStallLimit{500};

detail::RingQueue::Clock::time_point after(std::chrono::milliseconds timeout) {
  return detail::RingQueue::Clock::now() + std::max(timeout, std::chrono::milliseconds(0));
}

}  // namespace

struct Channel::Impl {
  std::string name;
  ChannelRole role = ChannelRole::Client;
  QueueNames queues;
  ChannelOptions options;
  std::unique_ptr<detail::RingQueue> incoming;  // the peer writes, we read
  std::unique_ptr<detail::RingQueue> outgoing;  // we write, the peer reads
  bool poisoned = false;
  std::uint64_t toOwnerIdentity = 0;   // owner: the queues it created, so that it never
  std::uint64_t toClientIdentity = 0;  // removes a later owner's queues of the same name

  // the next message can never arrive (its writer died or stopped mid-message, or the queue
  // is damaged), so nothing on these queues can be trusted any more
  [[noreturn]] void poison(const std::string& why) {
    poisoned = true;
    throw ChannelError("channel '" + name + "': receive failed (" + why +
                       "); the channel is poisoned" +
                       (role == ChannelRole::Owner ? " until reset()" : "; reconnect"));
  }

  void checkUsable() const {
    if (poisoned) {
      throw ChannelError("channel '" + name + "' is poisoned by an earlier failure" +
                         (role == ChannelRole::Owner ? "; call reset()" : "; reconnect"));
    }
  }
};

Channel Channel::createOwner(std::string_view name, const ChannelOptions& options) {
  if (options.maxMessageBytes == 0 || options.maxMessageBytes > kLargestMessageAllowed) {
    throw ChannelError("channel max message size must be 1 to " +
                       std::to_string(kLargestMessageAllowed) + " bytes, got " +
                       std::to_string(options.maxMessageBytes));
  }
  if (options.capacity == 0 || options.capacity > kLargestCapacityAllowed) {
    throw ChannelError("channel capacity must be 1 to " + std::to_string(kLargestCapacityAllowed) +
                       " messages, got " + std::to_string(options.capacity));
  }
  auto impl = std::make_unique<Impl>();
  impl->name = std::string(name);
  impl->role = ChannelRole::Owner;
  impl->queues = queueNames(name);
  impl->options = options;
  Channel channel(std::move(impl));
  channel.reset();
  return channel;
}

Channel Channel::openClient(std::string_view name, std::chrono::milliseconds timeout) {
  auto impl = std::make_unique<Impl>();
  impl->name = std::string(name);
  impl->role = ChannelRole::Client;
  impl->queues = queueNames(name);
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  // the owner may start after us: retry until both of its queues exist
  while (true) {
    if (!impl->incoming) impl->incoming = detail::tryOpenQueue(impl->queues.toClient);
    if (!impl->outgoing) impl->outgoing = detail::tryOpenQueue(impl->queues.toOwner);
    if (impl->incoming && impl->outgoing) break;
    if (std::chrono::steady_clock::now() >= deadline) {
      throw ChannelError("no viewer is serving channel '" + impl->name + "': queues '" +
                         impl->queues.toOwner + "' and '" + impl->queues.toClient +
                         "' did not both appear within " + std::to_string(timeout.count()) + " ms");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  impl->options.maxMessageBytes = impl->outgoing->maxMessageBytes();
  impl->options.capacity = impl->outgoing->capacity();
  return Channel(std::move(impl));
}

Channel::Channel(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Channel::Channel(Channel&& other) noexcept = default;

Channel& Channel::operator=(Channel&& other) noexcept {
  if (this != &other) {
    Channel old(std::move(*this));  // the old owner removes its queues here
    impl_ = std::move(other.impl_);
  }
  return *this;
}

Channel::~Channel() {
  if (!impl_) return;
  impl_->incoming.reset();
  impl_->outgoing.reset();
  if (impl_->role != ChannelRole::Owner) return;
  // remove our own queues only: a newer owner may have taken the name over
  if (detail::queueIdentity(impl_->queues.toOwner) == impl_->toOwnerIdentity) {
    detail::removeQueue(impl_->queues.toOwner);
  }
  if (detail::queueIdentity(impl_->queues.toClient) == impl_->toClientIdentity) {
    detail::removeQueue(impl_->queues.toClient);
  }
}

Channel::Impl& Channel::impl() const {
  if (!impl_) throw ChannelError("use of a moved-from channel");
  return *impl_;
}

bool Channel::send(std::span<const std::byte> message, std::chrono::milliseconds timeout) {
  Impl& s = impl();
  s.checkUsable();
  if (message.size() > s.options.maxMessageBytes) {
    throw ChannelError("channel '" + s.name + "': message of " + std::to_string(message.size()) +
                       " bytes exceeds the limit of " + std::to_string(s.options.maxMessageBytes) +
                       " bytes");
  }
  return s.outgoing->send(message, after(timeout));
}

std::optional<std::vector<std::byte>> Channel::receive(std::chrono::milliseconds timeout) {
  Impl& s = impl();
  s.checkUsable();
  std::vector<std::byte> message;
  switch (s.incoming->receive(message, after(timeout), kStallLimit)) {
    case detail::Take::Taken:
      return message;
    case detail::Take::TimedOut:
      return std::nullopt;
    case detail::Take::Stalled:
      s.poison("a writer left a message half written for " + std::to_string(kStallLimit.count()) +
               " ms: it died or stopped mid-message");
    case detail::Take::Corrupt:
      break;
  }
  s.poison("the next message of the queue has an impossible size: the queue is damaged");
}

void Channel::reset() {
  Impl& s = impl();
  if (s.role != ChannelRole::Owner) {
    throw ChannelError("channel '" + s.name + "': only the owner (viewer) can reset the channel");
  }
  s.incoming.reset();
  s.outgoing.reset();
  // refuse a name another live viewer serves; then remove stale (or our own old) queues first,
  // as a reused queue could hold a stale message or a slot a dead peer left half written
  detail::claimChannel(s.name);
  detail::removeQueue(s.queues.toOwner);
  detail::removeQueue(s.queues.toClient);
  s.incoming = detail::createQueue(s.queues.toOwner, s.options);
  try {
    s.outgoing = detail::createQueue(s.queues.toClient, s.options);
  } catch (...) {
    s.incoming.reset();
    detail::removeQueue(s.queues.toOwner);
    throw;
  }
  s.toOwnerIdentity = detail::queueIdentity(s.queues.toOwner);
  s.toClientIdentity = detail::queueIdentity(s.queues.toClient);
  s.poisoned = false;
}

bool Channel::poisoned() const {
  return impl().poisoned;
}
ChannelRole Channel::role() const {
  return impl().role;
}
const std::string& Channel::name() const {
  return impl().name;
}
std::size_t Channel::maxMessageBytes() const {
  return impl().options.maxMessageBytes;
}

}  // namespace bondsim::ipc
