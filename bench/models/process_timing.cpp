#include "process_timing.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <chrono>
#include <fstream>
#include <sstream>

extern char** environ;

namespace bondsim::models::bench {

Process runTimed(const std::vector<std::string>& args, const std::filesystem::path& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  Process p;
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  if (posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ) != 0) {
    posix_spawn_file_actions_destroy(&actions);
    p.output = "cannot start " + args[0];
    return p;
  }
  posix_spawn_file_actions_destroy(&actions);
  rusage usage{};
  wait4(pid, &p.status, 0, &usage);
  p.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  p.peakKiB = usage.ru_maxrss;
  const auto seconds = [](const timeval& t) { return t.tv_sec + 1e-6 * t.tv_usec; };
  p.cpuSeconds = seconds(usage.ru_utime) + seconds(usage.ru_stime);
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  p.output = text.str();
  return p;
}

}  // namespace bondsim::models::bench
