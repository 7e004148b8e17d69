#pragma once

namespace bondsim::ipc::detail {

/// Where a queue call can be made to die for the tests (BONDSIM_IPC_TEST_HOOK).
enum class HookPoint {
  Send,     ///< a slot is claimed, its message not yet written
  Receive,  ///< a message is taken, its slot not yet freed
};

/// Test hook: if $BONDSIM_IPC_TEST_HOOK is "<send|receive>:<n>:<abort|stop>", the n-th call
/// (1-based) of this process to reach `point` aborts or stops itself (SIGSTOP) right there, as a
/// process killed inside the queue's critical section would. Without the variable: nothing.
void testHook(HookPoint point);

}  // namespace bondsim::ipc::detail
