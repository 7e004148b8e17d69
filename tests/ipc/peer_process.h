#pragma once

#include <string>
#include <vector>

namespace bondsim::ipc::testing {

/// A child process started with posix_spawn; killed (SIGKILL) and reaped on destruction.
class PeerProcess {
 public:
  /// starts `program` with `args` (argv[1..]) and this process's environment plus `extraEnv`
  /// ("NAME=value" entries); throws std::runtime_error if spawning fails
  PeerProcess(const std::string& program, const std::vector<std::string>& args,
              const std::vector<std::string>& extraEnv = {});
  /// kills the child if still running and reaps it
  ~PeerProcess();
  PeerProcess(const PeerProcess&) = delete;
  PeerProcess& operator=(const PeerProcess&) = delete;

  /// the child's process id
  int pid() const { return pid_; }
  /// sends SIGKILL (the child stays a zombie until wait())
  void kill();
  /// true once the child is stopped by a signal (e.g. SIGSTOP), waiting up to `timeoutMs`
  bool waitStopped(int timeoutMs);
  /// waits up to `timeoutMs` for the child to end; its exit code, 128+signal, or -1 on timeout
  int wait(int timeoutMs);

 private:
  int pid_ = -1;
  bool reaped_ = false;
  int status_ = -1;
};

}  // namespace bondsim::ipc::testing
