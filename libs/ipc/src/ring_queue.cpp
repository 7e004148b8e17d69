#include "ring_queue.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <new>

#include "bondsim/ipc/channel_error.h"
#include "futex.h"
#include "ring_layout.h"
#include "test_hook.h"

namespace bondsim::ipc::detail {

namespace {

constexpr std::size_t kMaxCapacity = 4096;
constexpr std::size_t kMaxSlotBytes = 16u * 1024u * 1024u;

std::string shmPath(const std::string& name) {
  return "/" + name;
}

SlotHeader* slotAt(RingHeader* header, std::uint64_t position) {
  auto* first = reinterpret_cast<char*>(header) + (sizeof(RingHeader) + 63u) / 64u * 64u;
  const std::size_t index = static_cast<std::size_t>(position % header->capacity);
  return reinterpret_cast<SlotHeader*>(first + index * slotStride(header->slotBytes));
}

std::byte* bytesOf(SlotHeader* slot) {
  return reinterpret_cast<std::byte*>(slot + 1);
}

// the time left until `deadline`, never negative
std::chrono::nanoseconds left(RingQueue::Clock::time_point deadline) {
  return std::max(std::chrono::nanoseconds(0), deadline - RingQueue::Clock::now());
}

// registers a sleeper for the duration of one timed call, so that the other side wakes it
struct Sleeper {
  explicit Sleeper(std::atomic<std::uint32_t>& count) : count_(count) { count_.fetch_add(1); }
  ~Sleeper() { count_.fetch_sub(1); }
  Sleeper(const Sleeper&) = delete;
  Sleeper& operator=(const Sleeper&) = delete;
  std::atomic<std::uint32_t>& count_;
};

// moves `counter` (tail for writers, head for readers) one past the slot at its position, if
// that slot's seq is position + `ready` (0: free for a writer, 1: filled for a reader), and
// returns the slot; nullptr (with `position` where it stopped) if the slot is not ready
SlotHeader* claim(RingHeader* header, std::atomic<std::uint64_t>& counter, std::uint64_t ready,
                  std::uint64_t& position) {
  position = counter.load(std::memory_order_relaxed);
  while (true) {
    SlotHeader* slot = slotAt(header, position);
    const std::uint64_t seq = slot->seq.load(std::memory_order_acquire);
    const auto lag = static_cast<std::int64_t>(seq - (position + ready));
    if (lag == 0) {
      if (counter.compare_exchange_weak(position, position + 1, std::memory_order_relaxed)) {
        return slot;
      }
    } else if (lag < 0) {
      return nullptr;
    } else {
      position = counter.load(std::memory_order_relaxed);  // another process got it first
    }
  }
}

void bumpAndWake(std::atomic<std::uint32_t>& word, const std::atomic<std::uint32_t>& waiters) {
  word.fetch_add(1);
  if (waiters.load() != 0) futexWakeAll(word);
}

}  // namespace

RingQueue::RingQueue(void* base, std::size_t bytes)
    : base_(base), bytes_(bytes), header_(static_cast<RingHeader*>(base)) {}

RingQueue::~RingQueue() {
  ::munmap(base_, bytes_);
}

std::unique_ptr<RingQueue> RingQueue::create(const std::string& name, std::size_t capacity,
                                             std::size_t slotBytes) {
  const std::size_t bytes = segmentBytes(capacity, slotBytes);
  const auto fail = [&](const char* step) {
    throw ChannelError("cannot create queue '" + name + "': " + step + ": " + std::strerror(errno));
  };
  const int fd = ::shm_open(shmPath(name).c_str(), O_RDWR | O_CREAT | O_EXCL, 0600);
  if (fd < 0) fail("shm_open");
  void* base = MAP_FAILED;
  if (::fchmod(fd, 0600) == 0 && ::ftruncate(fd, static_cast<off_t>(bytes)) == 0) {
    base = ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
  }
  const int error = errno;
  ::close(fd);
  if (base == MAP_FAILED) {
    ::shm_unlink(shmPath(name).c_str());
    errno = error;
    fail("sizing or mapping the segment");
  }
  auto* header = new (base) RingHeader{};
  header->version = kRingVersion;
  header->ownerPid = static_cast<std::int32_t>(::getpid());
  header->capacity = capacity;
  header->slotBytes = slotBytes;
  header->totalBytes = bytes;
  for (std::uint64_t i = 0; i < capacity; ++i) new (slotAt(header, i)) SlotHeader{{i}, 0};
  header->ready.store(kRingReady, std::memory_order_release);
  return std::unique_ptr<RingQueue>(new RingQueue(base, bytes));
}

std::unique_ptr<RingQueue> RingQueue::tryOpen(const std::string& name) {
  const int fd = ::shm_open(shmPath(name).c_str(), O_RDWR, 0);
  if (fd < 0) return nullptr;
  struct stat info {};
  void* base = MAP_FAILED;
  std::size_t bytes = 0;
  if (::fstat(fd, &info) == 0 && info.st_size >= static_cast<off_t>(sizeof(RingHeader))) {
    bytes = static_cast<std::size_t>(info.st_size);
    base = ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
  }
  ::close(fd);
  if (base == MAP_FAILED) return nullptr;
  std::unique_ptr<RingQueue> queue(new RingQueue(base, bytes));
  const RingHeader& h = *queue->header_;
  // half made by an owner that is still at it (or crashed), or not a queue of ours at all
  const bool wellFormed =
      h.ready.load(std::memory_order_acquire) == kRingReady && h.version == kRingVersion &&
      h.capacity >= 1 && h.capacity <= kMaxCapacity && h.slotBytes >= 1 &&
      h.slotBytes <= kMaxSlotBytes && h.totalBytes == segmentBytes(h.capacity, h.slotBytes) &&
      h.totalBytes == bytes;
  return wellFormed ? std::move(queue) : nullptr;
}

bool RingQueue::tryPut(std::span<const std::byte> message) {
  RingHeader& h = *header_;
  std::uint64_t position = 0;
  SlotHeader* slot = claim(header_, h.tail, 0, position);
  if (slot == nullptr) return false;  // the slot of the previous lap is not freed yet: full
  testHook(HookPoint::Send);
  slot->size = message.size();
  if (!message.empty()) std::memcpy(bytesOf(slot), message.data(), message.size());
  slot->seq.store(position + 1, std::memory_order_release);
  bumpAndWake(h.filled, h.fillWaiters);
  return true;
}

Take RingQueue::tryTake(std::vector<std::byte>& out, std::uint64_t& unfilledAt) {
  RingHeader& h = *header_;
  std::uint64_t position = 0;
  SlotHeader* slot = claim(header_, h.head, 1, position);
  if (slot == nullptr) {
    // empty, unless a writer has claimed this slot and not filled it yet
    if (static_cast<std::int64_t>(h.tail.load() - position) <= 0) return Take::TimedOut;
    unfilledAt = position;
    return Take::Stalled;
  }
  testHook(HookPoint::Receive);
  const std::uint64_t size = slot->size;
  if (size > h.slotBytes) return Take::Corrupt;  // the slot stays taken: the queue is done
  out.assign(bytesOf(slot), bytesOf(slot) + size);
  slot->seq.store(position + h.capacity, std::memory_order_release);
  bumpAndWake(h.freed, h.freeWaiters);
  return Take::Taken;
}

bool RingQueue::send(std::span<const std::byte> message, Clock::time_point deadline) {
  RingHeader& h = *header_;
  Sleeper sleeper(h.freeWaiters);
  while (true) {
    const std::uint32_t seen = h.freed.load();
    if (tryPut(message)) return true;
    if (Clock::now() >= deadline) return false;
    futexWait(h.freed, seen, left(deadline));
  }
}

Take RingQueue::receive(std::vector<std::byte>& out, Clock::time_point deadline,
                        std::chrono::milliseconds stallLimit) {
  RingHeader& h = *header_;
  Sleeper sleeper(h.fillWaiters);
  while (true) {
    const std::uint32_t seen = h.filled.load();
    std::uint64_t unfilledAt = 0;
    const Take take = tryTake(out, unfilledAt);
    if (take == Take::Taken || take == Take::Corrupt) {
      stalledAt_.reset();
      return take;
    }
    const auto now = Clock::now();
    auto wakeAt = deadline;
    if (take == Take::Stalled) {
      // a writer is between claiming a slot and filling it, or died (or stopped) there
      if (stalledAt_ != unfilledAt) {
        stalledAt_ = unfilledAt;
        stalledSince_ = now;
      }
      if (now - stalledSince_ >= stallLimit) return Take::Stalled;
      wakeAt = std::min(deadline, stalledSince_ + stallLimit);
    } else {
      stalledAt_.reset();
    }
    if (now >= deadline) return Take::TimedOut;
    futexWait(h.filled, seen, left(wakeAt));
  }
}

std::size_t RingQueue::capacity() const {
  return header_->capacity;
}
std::size_t RingQueue::maxMessageBytes() const {
  return header_->slotBytes;
}
int RingQueue::ownerPid() const {
  return header_->ownerPid;
}

}  // namespace bondsim::ipc::detail
