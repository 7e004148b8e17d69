#include "test_hook.h"

#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <string>

namespace bondsim::ipc::detail {

namespace {

struct Hook {
  bool active = false;
  HookPoint point = HookPoint::Send;
  long when = 0;  // 1-based call count
  bool stop = false;
};

Hook parse(const char* text) {
  Hook hook;
  if (text == nullptr) return hook;
  const std::string s(text);
  const auto first = s.find(':');
  const auto second = s.find(':', first == std::string::npos ? first : first + 1);
  if (first == std::string::npos || second == std::string::npos) return hook;
  const std::string where = s.substr(0, first);
  const std::string how = s.substr(second + 1);
  hook.when = std::strtol(s.c_str() + first + 1, nullptr, 10);
  if ((where != "send" && where != "receive") || (how != "abort" && how != "stop") ||
      hook.when < 1) {
    return hook;
  }
  hook.point = where == "send" ? HookPoint::Send : HookPoint::Receive;
  hook.stop = how == "stop";
  hook.active = true;
  return hook;
}

}  // namespace

void testHook(HookPoint point) {
  // read once per process: a forked child reads its own environment and counts afresh
  static std::atomic<pid_t> readBy{0};
  static Hook hook;
  static std::atomic<long> calls{0};
  const pid_t self = ::getpid();
  if (readBy.load() != self) {
    hook = parse(std::getenv("BONDSIM_IPC_TEST_HOOK"));
    calls = 0;
    readBy = self;
  }
  if (!hook.active || hook.point != point) return;
  if (calls.fetch_add(1) + 1 != hook.when) return;
  if (hook.stop) {
    ::raise(SIGSTOP);
  } else {
    const rlimit noCore{0, 0};
    ::setrlimit(RLIMIT_CORE, &noCore);  // a test's planned death leaves no core file
    std::abort();
  }
}

}  // namespace bondsim::ipc::detail
