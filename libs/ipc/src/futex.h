#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>

namespace bondsim::ipc::detail {

/// Sleeps while `word` (in memory shared between processes) still holds `expected`, for at
/// most `timeout` (rounded up to 1 µs); returns early on a wake, a signal or a changed value.
/// No lock is involved: a peer that dies at any point cannot make this wait longer.
void futexWait(std::atomic<std::uint32_t>& word, std::uint32_t expected,
               std::chrono::nanoseconds timeout);

/// Wakes every process sleeping in futexWait() on `word`.
void futexWakeAll(std::atomic<std::uint32_t>& word);

}  // namespace bondsim::ipc::detail
