#pragma once

// whole processes timed as a user sees them: the benches that run the product itself

#include <filesystem>
#include <string>
#include <vector>

namespace bondsim::models::bench {

/// A finished child process.
struct Process {
  int status = -1;           ///< wait status (0: exited with 0)
  double wallSeconds = 0.0;  ///< from spawn to exit [s]
  long peakKiB = 0;          ///< its peak resident memory [KiB]
  double cpuSeconds = 0.0;   ///< user + system CPU time [s]
  std::string output;        ///< stdout and stderr, interleaved
};

/// Runs `args` (args[0] an absolute path, no shell) with stdout and stderr into `log`, waits,
/// and measures it.
Process runTimed(const std::vector<std::string>& args, const std::filesystem::path& log);

}  // namespace bondsim::models::bench
