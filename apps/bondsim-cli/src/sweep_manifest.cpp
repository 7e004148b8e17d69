#include "sweep_manifest.h"

#include <charconv>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "csv_writer.h"

namespace bondsim::cli {

std::string manifestLine(const SweepRun& run) {
  std::string line = run.id;
  for (const auto& [name, value] : run.sets)
    line += " --set " + name + "=" + formatCsvNumber(value);
  return line;
}

void writeManifest(const std::filesystem::path& file, const std::vector<SweepRun>& runs) {
  std::string text;
  for (const SweepRun& run : runs) text += manifestLine(run) + "\n";
  writeTextFile(file, text, false);
}

std::vector<SweepRun> readManifest(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot read the manifest");
  std::vector<SweepRun> runs;
  int lineNumber = 0;
  for (std::string line; std::getline(in, line);) {
    ++lineNumber;
    const auto fail = [&](const std::string& why) {
      return std::runtime_error(file.string() + ":" + std::to_string(lineNumber) + ": " + why);
    };
    std::stringstream words(line);
    SweepRun run;
    if (!(words >> run.id)) throw fail("an empty line (expected ID --set NAME=VALUE ...)");
    for (std::string flag, set; words >> flag;) {
      const size_t eq = (words >> set) ? set.find('=') : std::string::npos;
      double v = 0.0;
      const char* end = set.data() + set.size();
      if (flag != "--set" || eq == std::string::npos || eq == 0 ||
          std::from_chars(set.data() + eq + 1, end, v).ptr != end) {
        throw fail("expected --set NAME=VALUE, got '" + flag + " " + set + "'");
      }
      run.sets.emplace_back(set.substr(0, eq), v);
    }
    runs.push_back(std::move(run));
  }
  return runs;
}

std::string shellQuote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::string runScript(const SweepSetup& setup) {
  std::string args;
  for (const std::string& a : setup.runArgs) args += " " + shellQuote(a);
  return "#!/usr/bin/env bash\n"
         "# One run of a BondSim sweep (written by bondsim-cli sweep): bash run.sh ID\n"
         "# runs manifest line ID into runs/ID.csv, its log in runs/ID.log.\n"
         "# BONDSIM_DRY_RUN=1 prints the command instead of running it.\n"
         "set -euo pipefail\n"
         "dir=" +
         shellQuote(setup.dir.string()) +
         "\n"
         "id=${1:?usage: run.sh ID}\n"
         "line=$(grep -m1 -e \"^$id \" -e \"^$id\\$\" \"$dir/manifest.txt\") ||\n"
         "  { echo \"run.sh: no run '$id' in $dir/manifest.txt\" >&2; exit 2; }\n"
         "read -r -a sets <<<\"${line#\"$id\"}\"\n"
         "command=(" +
         shellQuote(setup.cli) + " run " + shellQuote(setup.model) + " \"${sets[@]}\"" + args +
         " --out \"$dir/runs/$id.csv\" --quiet)\n"
         "if [[ -n \"${BONDSIM_DRY_RUN:-}\" ]]; then\n"
         "  printf '%q ' \"${command[@]}\"; echo\n"
         "  exit 0\n"
         "fi\n"
         "mkdir -p \"$dir/runs\"\n"
         "\"${command[@]}\" >\"$dir/runs/$id.log\" 2>&1 ||\n"
         "  { status=$?; echo \"run.sh: run $id failed (exit $status), see $dir/runs/$id.log\" >&2;"
         " exit $status; }\n";
}

std::string slurmScript(const SweepSetup& setup, std::size_t runs, int jobs) {
  const std::string dir = setup.dir.string();
  return "#!/usr/bin/env bash\n"
         "#SBATCH --job-name=bondsim-sweep\n"
         "#SBATCH --array=1-" +
         std::to_string(runs) + (jobs > 0 ? "%" + std::to_string(jobs) : "") +
         "\n"
         "#SBATCH --output=" +
         dir +
         "/slurm/%A_%a.log\n"
         "# A BondSim sweep as a Slurm job array (written by bondsim-cli sweep --slurm):\n"
         "# submit with `sbatch " +
         dir +
         "/slurm.sh`; task K runs line K of manifest.txt.\n"
         "# Dry run of task K: BONDSIM_DRY_RUN=1 SLURM_ARRAY_TASK_ID=K bash slurm.sh\n"
         "set -euo pipefail\n"
         "dir=" +
         shellQuote(dir) +
         "\n"
         "task=${SLURM_ARRAY_TASK_ID:?submit with sbatch, or set SLURM_ARRAY_TASK_ID}\n"
         "id=$(sed -n \"${task}{s/ .*//;p;q}\" \"$dir/manifest.txt\")\n"
         "[[ -n \"$id\" ]] || { echo \"slurm.sh: no line $task in $dir/manifest.txt\" >&2; exit 2; "
         "}\n"
         "exec bash \"$dir/run.sh\" \"$id\"\n";
}

void writeTextFile(const std::filesystem::path& file, const std::string& text, bool executable) {
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out.flush()) throw std::runtime_error(file.string() + ": cannot write");
  }
  if (executable) {
    std::error_code ec;
    std::filesystem::permissions(file,
                                 std::filesystem::perms::owner_exec |
                                     std::filesystem::perms::group_exec |
                                     std::filesystem::perms::others_exec,
                                 std::filesystem::perm_options::add, ec);
  }
}

}  // namespace bondsim::cli
