#include "sweep_command.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "sweep_manifest.h"

namespace bondsim::cli {

namespace fs = std::filesystem;

namespace {

// the folder of an executable named `program` on $PATH, or "" when there is none
std::string onPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::string rest = path ? path : "";
  for (size_t start = 0; start <= rest.size();) {
    const size_t colon = std::min(rest.find(':', start), rest.size());
    const fs::path candidate = fs::path(rest.substr(start, colon - start)) / program;
    if (colon > start && ::access(candidate.c_str(), X_OK) == 0) return candidate.string();
    start = colon + 1;
  }
  return "";
}

// writes manifest.txt and run.sh for a new sweep; returns the number of runs
std::size_t writeSweep(const SweepOptions& o, const fs::path& dir) {
  if (fs::exists(dir / "manifest.txt")) {
    throw std::runtime_error(dir.string() +
                             " already holds a sweep: finish it with --resume, or choose another "
                             "--out");
  }
  if (!fs::is_regular_file(o.model)) throw std::runtime_error(o.model + ": no such model file");
  fs::create_directories(dir / "runs");
  const auto runs = expandSweep(o.grid, o.random, o.samples, o.seed);
  writeManifest(dir / "manifest.txt", runs);
  const SweepSetup setup{dir, fs::read_symlink("/proc/self/exe").string(),
                         fs::absolute(o.model).lexically_normal().string(), o.runArgs};
  writeTextFile(dir / "run.sh", runScript(setup), true);
  if (o.slurm) {
    fs::create_directories(dir / "slurm");
    writeTextFile(dir / "slurm.sh", slurmScript(setup, runs.size(), o.jobs), true);
  }
  return runs.size();
}

// the own engine: one run after another, skipping runs whose CSV is there already
int runSerially(const fs::path& dir, bool quiet, std::ostream& err) {
  const auto runs = readManifest(dir / "manifest.txt");
  int failed = 0;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const std::string& id = runs[k].id;
    if (fs::exists(dir / "runs" / (id + ".csv"))) continue;
    const std::string command =
        "bash " + shellQuote((dir / "run.sh").string()) + " " + shellQuote(id);
    const int status = std::system(command.c_str());
    if (status != 0) ++failed;
    if (!quiet) {
      err << "bondsim-cli: sweep: run " << k + 1 << " of " << runs.size() << " (" << id << ") "
          << (status == 0 ? "done" : "failed") << "\n";
    }
  }
  return failed == 0 ? 0 : 1;
}

}  // namespace

int runSweep(const SweepOptions& o, std::ostream& out, std::ostream& err) {
  const fs::path dir = fs::absolute(o.out).lexically_normal();
  try {
    if (o.resume) {
      if (!fs::exists(dir / "manifest.txt") || !fs::exists(dir / "run.sh")) {
        throw std::runtime_error(dir.string() + " holds no sweep (no manifest.txt and run.sh)");
      }
    } else {
      const std::size_t runs = writeSweep(o, dir);
      out << "bondsim-cli: sweep of " << runs << " runs: " << (dir / "manifest.txt").string()
          << "\n";
      if (o.slurm) {
        out << "bondsim-cli: submit it with: sbatch " << (dir / "slurm.sh").string() << "\n";
        return 0;
      }
    }
    const std::string parallel = o.serial ? "" : onPath("parallel");
    if (parallel.empty()) return runSerially(dir, o.quiet, err);

    // GNU parallel runs the manifest; its joblog lets --resume skip the finished runs
    std::vector<std::string> args{parallel, "--will-cite", "--colsep",
                                  " ",      "--joblog",    (dir / "joblog.tsv").string()};
    if (o.jobs > 0) args.insert(args.end(), {"--jobs", std::to_string(o.jobs)});
    if (o.resume) args.push_back("--resume-failed");
    if (!o.quiet) args.push_back("--bar");
    args.insert(args.end(),
                {"-a", (dir / "manifest.txt").string(), "bash", (dir / "run.sh").string(), "{1}"});
    out.flush();
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(parallel.c_str(), argv.data());
    throw std::runtime_error(parallel + ": cannot start GNU parallel");
  } catch (const std::exception& e) {
    err << "bondsim-cli: sweep: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace bondsim::cli
