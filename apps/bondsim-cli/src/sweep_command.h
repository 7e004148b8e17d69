#pragma once

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "sweep_spec.h"

namespace bondsim::cli {

/// Everything `bondsim-cli sweep` reads from its command line.
struct SweepOptions {
  std::string model;                    ///< the model file
  std::vector<GridAxis> grid;           ///< --grid NAME=FROM:TO:COUNT or NAME=V1,V2
  std::vector<RandomParameter> random;  ///< --random NAME=normal(M,SD) | uniform(LO,HI)
  int samples = 1;                      ///< --samples: draws per grid point
  std::uint64_t seed = 1;               ///< --seed of the random draws
  std::string out;                      ///< --out DIR: the sweep folder
  int jobs = 0;                         ///< --jobs N for GNU parallel (0 = one per core)
  bool slurm = false;                   ///< --slurm: write slurm.sh instead of running
  bool serial = false;                  ///< --serial: the own loop even with parallel installed
  bool resume = false;                  ///< --resume: finish the sweep already in --out
  bool quiet = false;                   ///< --quiet: no progress bar
  std::vector<std::string> runArgs;     ///< after --: options given to every `run`
};

/// Parses the arguments after `sweep`; returns an error text or nullopt.
std::optional<std::string> parseSweepOptions(const std::vector<std::string>& args,
                                             SweepOptions& out);

/// Writes the sweep folder (manifest.txt, run.sh, and slurm.sh with --slurm) and runs it:
/// through GNU parallel when installed (this process becomes parallel), else one run after
/// another. Each run is the running program's `run` (/proc/self/exe). Returns the exit
/// code: 0 when every run succeeded, 1 when one failed or the folder could not be written.
int runSweep(const SweepOptions& options, std::ostream& out, std::ostream& err);

}  // namespace bondsim::cli
