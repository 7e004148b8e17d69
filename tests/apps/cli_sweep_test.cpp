// bondsim-cli sweep and collect as processes: GNU parallel, resume, the own loop, Slurm
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <numeric>
#include <sstream>
#include <thread>

#include "closed_forms.h"
#include "run_process.h"
#include "test_files.h"

namespace {

namespace fs = std::filesystem;
using bondsim::testing::readText;
using bondsim::testing::runProcess;

const std::string kModel =
    std::string(BONDSIM_SOURCE_DIR) + "/models/examples/mass_spring_damper.bgm";
// 5 x 4 = 20 runs, all underdamped (b^2 < 4 k m)
const std::vector<std::string> kGrid{"--grid", "k=20:60:5", "--grid", "b=1,2,3,4"};
const std::vector<std::string> kRunArgs{"--t-end", "2", "--output-interval", "0.001"};

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(BONDSIM_BINARY_DIR) / "sweep-e2e" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::vector<std::string> sweepArgs(const fs::path& dir, std::vector<std::string> extra) {
  std::vector<std::string> args{"sweep", kModel, "--out", dir.string()};
  args.insert(args.end(), kGrid.begin(), kGrid.end());
  args.insert(args.end(), extra.begin(), extra.end());
  args.push_back("--");
  args.insert(args.end(), kRunArgs.begin(), kRunArgs.end());
  return args;
}

// the manifest's lines
std::vector<std::string> manifest(const fs::path& dir) {
  std::vector<std::string> lines;
  std::stringstream in(readText((dir / "manifest.txt").string()));
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// every run of the sweep folder is the same CSV, byte for byte, as the run made directly
void expectSameAsDirectRuns(const fs::path& dir) {
  const auto lines = manifest(dir);
  ASSERT_EQ(lines.size(), 20u);
  for (const std::string& line : lines) {
    std::stringstream words(line);
    std::string id;
    words >> id;
    std::vector<std::string> args{"run", kModel};
    for (std::string w; words >> w;) args.push_back(w);
    args.insert(args.end(), kRunArgs.begin(), kRunArgs.end());
    const fs::path direct = dir / ("direct_" + id + ".csv");
    args.insert(args.end(), {"--out", direct.string(), "--quiet"});
    const auto r = runProcess(BONDSIM_CLI, args);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const std::string swept = readText((dir / "runs" / (id + ".csv")).string());
    EXPECT_FALSE(swept.empty()) << id;
    EXPECT_EQ(swept, readText(direct.string())) << line;
  }
}

// GNU parallel's joblog: the sequence number of each job that exited with 0, in log order
std::vector<int> succeededJobs(const fs::path& dir) {
  std::stringstream log(readText((dir / "joblog.tsv").string()));
  std::vector<int> seqs;
  std::string line;
  std::getline(log, line);  // Seq Host Starttime JobRuntime Send Receive Exitval Signal Command
  while (std::getline(log, line)) {
    std::vector<std::string> fields;
    std::stringstream cells(line);
    for (std::string f; std::getline(cells, f, '\t');) fields.push_back(f);
    if (fields.size() >= 8 && fields[6] == "0" && fields[7] == "0") {
      seqs.push_back(std::stoi(fields[0]));
    }
  }
  return seqs;
}

TEST(CliSweep, TwentyRunsThroughGnuParallelMatchDirectRuns) {
  const fs::path dir = scratch("parallel");
  const auto r = runProcess(BONDSIM_CLI, sweepArgs(dir, {"--jobs", "2"}));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("sweep of 20 runs"), std::string::npos) << r.output;
  EXPECT_EQ(manifest(dir).front(), "r0001 --set k=20 --set b=1");
  EXPECT_EQ(manifest(dir).back(), "r0020 --set k=60 --set b=4");
  EXPECT_EQ(succeededJobs(dir).size(), 20u);  // GNU parallel ran them: its joblog lists all
  expectSameAsDirectRuns(dir);

  // collect: the peak of each step response against the closed form
  const auto c = runProcess(
      BONDSIM_CLI, {"collect", dir.string(), "--metric", "max(x)", "--metric", "final(x)"});
  ASSERT_EQ(c.exitCode, 0) << c.output;
  std::stringstream results(readText((dir / "results.csv").string()));
  std::string line;
  std::getline(results, line);
  EXPECT_EQ(line, "id,k,b,max(x),final(x)");
  std::vector<std::vector<double>> table;  // k, b, max(x), final(x) of each run
  for (int i = 1; std::getline(results, line); ++i) {
    std::stringstream cells(line);
    std::string cell;
    std::getline(cells, cell, ',');
    EXPECT_EQ(cell, manifest(dir)[i - 1].substr(0, 5));
    table.emplace_back();
    while (std::getline(cells, cell, ',')) table.back().push_back(std::stod(cell));
  }
  ASSERT_EQ(table.size(), 20u);
  for (size_t i = 0; i < 20; ++i) {
    ASSERT_EQ(table[i].size(), 4u);
    const double m = 1, F0 = 10, k = table[i][0], b = table[i][1];
    const double zeta = b / (2 * std::sqrt(k * m));
    const double peak = F0 / k * (1 + std::exp(-zeta * M_PI / std::sqrt(1 - zeta * zeta)));
    EXPECT_NEAR(table[i][2], peak, 1e-4 * peak) << i;
    const double last = bondsim::testing::stepResponse(m, b, k, F0, 0.1, 2.0);
    EXPECT_NEAR(table[i][3], last, 1e-4 * F0 / k) << i;
  }
  const std::string png = readText((dir / "results.png").string());
  EXPECT_EQ(png.substr(1, 3), "PNG");
}

TEST(CliSweep, AKilledSweepResumesWithoutRepeatingFinishedRuns) {
  const fs::path dir = scratch("resume");
  const int pid = bondsim::testing::startProcess(BONDSIM_CLI, sweepArgs(dir, {"--jobs", "1"}),
                                                 (dir.parent_path() / "resume.log").string());
  // kill GNU parallel (the sweep's process) once a few runs have finished
  for (int i = 0; i < 6000 && succeededJobs(dir).size() < 3; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ::kill(pid, SIGTERM);
  EXPECT_NE(bondsim::testing::waitProcessFor(pid, 60), 0);
  const std::vector<int> before = succeededJobs(dir);
  ASSERT_GE(before.size(), 3u);
  ASSERT_LT(before.size(), 20u) << "the sweep finished before it was killed";

  const auto r =
      runProcess(BONDSIM_CLI, {"sweep", "--resume", "--out", dir.string(), "--jobs", "2"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  // every job succeeded once, and the ones done before the kill did not run again
  std::vector<int> after = succeededJobs(dir);
  EXPECT_EQ(std::vector<int>(after.begin(), after.begin() + before.size()), before);
  std::sort(after.begin(), after.end());
  std::vector<int> all(20);
  std::iota(all.begin(), all.end(), 1);
  EXPECT_EQ(after, all) << readText((dir / "joblog.tsv").string());
  expectSameAsDirectRuns(dir);
}

TEST(CliSweep, TheOwnSerialLoopRunsTheSameManifestAndResumes) {
  const fs::path dir = scratch("serial");
  const auto r = runProcess(BONDSIM_CLI, sweepArgs(dir, {"--serial"}));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_FALSE(fs::exists(dir / "joblog.tsv"));
  expectSameAsDirectRuns(dir);
  // a lost result runs again on --resume, and only that one
  fs::remove(dir / "runs" / "r0007.csv");
  const auto again =
      runProcess(BONDSIM_CLI, {"sweep", "--resume", "--serial", "--out", dir.string()});
  ASSERT_EQ(again.exitCode, 0) << again.output;
  EXPECT_NE(again.output.find("run 7 of 20 (r0007) done"), std::string::npos) << again.output;
  EXPECT_EQ(again.output.find("(r0006)"), std::string::npos) << again.output;
  EXPECT_TRUE(fs::exists(dir / "runs" / "r0007.csv"));
}

TEST(CliSweep, SlurmScriptPassesBashAndDryRunsEachManifestLine) {
  const fs::path dir = scratch("slurm");
  const auto r = runProcess(BONDSIM_CLI, sweepArgs(dir, {"--slurm", "--jobs", "4"}));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("sbatch " + (dir / "slurm.sh").string()), std::string::npos) << r.output;
  EXPECT_TRUE(fs::is_empty(dir / "runs"));  // written, not run
  const std::string script = (dir / "slurm.sh").string();
  const auto syntax = runProcess("/bin/bash", {"-n", script});
  EXPECT_EQ(syntax.exitCode, 0) << syntax.output;
  EXPECT_NE(readText(script).find("#SBATCH --array=1-20%4\n"), std::string::npos);
  const auto lines = manifest(dir);
  for (size_t task = 1; task <= lines.size(); ++task) {
    const auto dry = runProcess(
        "/usr/bin/env",
        {"BONDSIM_DRY_RUN=1", "SLURM_ARRAY_TASK_ID=" + std::to_string(task), "/bin/bash", script});
    ASSERT_EQ(dry.exitCode, 0) << dry.output;
    // the printed command holds the line's --set arguments and its own results file
    const std::string& line = lines[task - 1];
    const std::string id = line.substr(0, line.find(' '));
    EXPECT_NE(dry.output.find(line.substr(id.size() + 1) + " --t-end 2"), std::string::npos)
        << dry.output;
    EXPECT_NE(dry.output.find("/runs/" + id + ".csv --quiet"), std::string::npos) << dry.output;
  }
  EXPECT_TRUE(fs::is_empty(dir / "runs"));
  const auto past = runProcess("/usr/bin/env", {"SLURM_ARRAY_TASK_ID=21", "/bin/bash", script});
  EXPECT_EQ(past.exitCode, 2);
  EXPECT_NE(past.output.find("no line 21 in"), std::string::npos) << past.output;
}

TEST(CliSweep, AFolderWithASweepIsNotOverwritten) {
  const fs::path dir = scratch("twice");
  ASSERT_EQ(runProcess(BONDSIM_CLI, sweepArgs(dir, {"--slurm"})).exitCode, 0);
  const auto r = runProcess(BONDSIM_CLI, sweepArgs(dir, {"--slurm"}));
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("already holds a sweep: finish it with --resume"), std::string::npos)
      << r.output;
}

}  // namespace
