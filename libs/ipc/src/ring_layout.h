#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>

namespace bondsim::ipc::detail {

/// "BSQ1": the first word of a queue segment once it is usable.
inline constexpr std::uint32_t kRingReady = 0x31515342u;
/// Layout version; a client refuses a segment of another version.
inline constexpr std::uint32_t kRingVersion = 1;

/// The start of one queue's shared memory segment. A bounded queue after Vyukov's: `tail`
/// counts slots claimed by writers, `head` slots taken by readers, and each slot's `seq` says
/// whose turn it is. Nothing is locked: a process that dies at any point leaves at most one
/// slot claimed and never filled (or taken and never freed), which the others can see.
struct RingHeader {
  std::atomic<std::uint32_t> ready;  ///< kRingReady once the owner has filled in the header
  std::uint32_t version = 0;         ///< kRingVersion
  std::int32_t ownerPid = 0;         ///< the process that created the queue (the viewer)
  std::uint32_t reserved = 0;
  std::uint64_t capacity = 0;                     ///< slots (messages), 1..4096
  std::uint64_t slotBytes = 0;                    ///< largest message, bytes
  std::uint64_t totalBytes = 0;                   ///< size of the whole segment, bytes
  alignas(64) std::atomic<std::uint64_t> tail;    ///< next position a writer claims
  alignas(64) std::atomic<std::uint64_t> head;    ///< next position a reader takes
  alignas(64) std::atomic<std::uint32_t> filled;  ///< futex: bumped after each message is filled
  std::atomic<std::uint32_t> fillWaiters;         ///< readers sleeping on `filled`
  alignas(64) std::atomic<std::uint32_t> freed;   ///< futex: bumped after each slot is freed
  std::atomic<std::uint32_t> freeWaiters;         ///< writers sleeping on `freed`
};

/// The header of one slot; its message bytes follow.
struct SlotHeader {
  std::atomic<std::uint64_t> seq;  ///< pos: free for the writer of pos; pos + 1: filled
  std::uint64_t size = 0;          ///< bytes of the message in the slot
};

static_assert(std::atomic<std::uint64_t>::is_always_lock_free,
              "the queue needs lock-free 64-bit atomics in shared memory");

/// Bytes from one slot's start to the next one's (cache-line aligned).
constexpr std::size_t slotStride(std::size_t slotBytes) {
  return (sizeof(SlotHeader) + slotBytes + 63u) / 64u * 64u;
}

/// Bytes of a segment with `capacity` slots of `slotBytes`.
constexpr std::size_t segmentBytes(std::size_t capacity, std::size_t slotBytes) {
  return (sizeof(RingHeader) + 63u) / 64u * 64u + capacity * slotStride(slotBytes);
}

}  // namespace bondsim::ipc::detail
