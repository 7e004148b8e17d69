#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "sweep_spec.h"

namespace bondsim::cli {

/// What a sweep folder runs: the program, the model and the options of every run.
struct SweepSetup {
  std::filesystem::path dir;         ///< the sweep folder (absolute)
  std::string cli;                   ///< the bondsim-cli that runs each run (absolute)
  std::string model;                 ///< the model file (absolute)
  std::vector<std::string> runArgs;  ///< options of `run` given to every run (after --)
};

/// One manifest line: "ID --set NAME=VALUE --set NAME2=VALUE2" (values read back exactly).
std::string manifestLine(const SweepRun& run);

/// Writes dir/manifest.txt; throws std::runtime_error naming the file.
void writeManifest(const std::filesystem::path& file, const std::vector<SweepRun>& runs);

/// Reads a manifest; throws std::runtime_error naming the file and line of a bad entry.
std::vector<SweepRun> readManifest(const std::filesystem::path& file);

/// The text of dir/run.sh: `bash run.sh ID` runs that manifest line into runs/ID.csv
/// (its log in runs/ID.log); with BONDSIM_DRY_RUN=1 it prints the command instead.
std::string runScript(const SweepSetup& setup);

/// The text of dir/slurm.sh: an `sbatch --array=1-N` job, task K runs manifest line K
/// through run.sh; `jobs` > 0 caps the tasks running at once.
std::string slurmScript(const SweepSetup& setup, std::size_t runs, int jobs);

/// Writes `text` to `file` (mode 0755 when `executable`); throws std::runtime_error.
void writeTextFile(const std::filesystem::path& file, const std::string& text, bool executable);

/// `text` in single quotes for bash.
std::string shellQuote(const std::string& text);

}  // namespace bondsim::cli
