#include "cli_options.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "plot_loader.h"
#include "run_process.h"
#include "test_files.h"

namespace bondsim::cli {
namespace {

struct CliRun {
  int code;
  std::string out;
  std::string err;
};

CliRun run(const std::vector<std::string>& args) {
  std::ostringstream out, err;
  const int code = runCli(args, out, err);
  return {code, out.str(), err.str()};
}

TEST(CliOptions, HelpPrintsUsageAndSucceeds) {
  const CliRun r = run({"--help"});
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("Usage: bondsim-cli"), std::string::npos);
  EXPECT_TRUE(r.err.empty());
}

TEST(CliOptions, HelpAfterACommandPrintsUsageAndSucceeds) {
  for (const std::string command : {"info", "run", "sweep", "collect", "arrange"}) {
    for (const std::string help : {"--help", "-h"}) {
      const CliRun r = run({command, "model.bgm", help});
      EXPECT_EQ(r.code, 0) << command << " " << help;
      EXPECT_NE(r.out.find("Usage: bondsim-cli"), std::string::npos) << command;
      EXPECT_TRUE(r.err.empty()) << r.err;
    }
  }
}

TEST(CliOptions, VersionPrintsTheProjectVersion) {
  const CliRun r = run({"--version"});
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.out, std::string("bondsim-cli ") + BONDSIM_VERSION + "\n");
}

TEST(CliOptions, UnknownOptionIsAnErrorNamingIt) {
  const CliRun r = run({"--frobnicate"});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "bondsim-cli: unknown option '--frobnicate' (see --help)\n");
}

TEST(CliOptions, NoArgumentsIsAnError) {
  const CliRun r = run({});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "bondsim-cli: no command given (see --help)\n");
}

// the real executable, with its real exit codes
TEST(CliExecutable, ExitCodesAreReal) {
  using bondsim::testing::runProcess;
  EXPECT_EQ(runProcess(BONDSIM_CLI, {"--help"}).exitCode, 0);
  const auto version = runProcess(BONDSIM_CLI, {"--version"});
  EXPECT_EQ(version.exitCode, 0);
  EXPECT_EQ(version.output, std::string("bondsim-cli ") + BONDSIM_VERSION + "\n");
  const auto bad = runProcess(BONDSIM_CLI, {"--nope"});
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_NE(bad.output.find("unknown option '--nope'"), std::string::npos);
}

TEST(CliOptions, StructuralErrorNamesTheFileLineAndComponent) {
  const std::string file = BONDSIM_SOURCE_DIR "/tests/apps/data/malformed_two_efforts.bgm";
  const CliRun r = run({"info", file});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find(file + ":5: <component name=\"Battery\">: structurally singular model; "
                              "over-determined: the equations Battery: effort source, Mains: "
                              "effort source"),
            std::string::npos)
      << r.err;
}

// the CLI starts without Qt: the plot image code is a module loaded only to draw a PNG
TEST(CliExecutable, LinksNoQtOpenGlChartsOrVtk) {
  const auto ldd = bondsim::testing::runProcess("/usr/bin/ldd", {BONDSIM_CLI});
  ASSERT_EQ(ldd.exitCode, 0) << ldd.output;
  EXPECT_NE(ldd.output.find("libsundials_ida"), std::string::npos) << ldd.output;
  for (const char* library : {"libQt6", "libGL", "libEGL", "libOpenGL", "libvtk", "libX11"}) {
    EXPECT_EQ(ldd.output.find(library), std::string::npos) << library << " in\n" << ldd.output;
  }
}

TEST(CliExecutable, DrawsAPlotThroughTheModuleBesideIt) {
  // in this build's scratch folder: a fixed name in /tmp would be shared by every build and user
  const std::string png = bondsim::testing::scratchFile(BONDSIM_BINARY_DIR, "cli_module_plot.png");
  const auto r = bondsim::testing::runProcess(
      BONDSIM_CLI, {"run", BONDSIM_SOURCE_DIR "/models/examples/rlc.bgm", "--out",
                    bondsim::testing::scratchFile(BONDSIM_BINARY_DIR, "cli_module_plot.csv"),
                    "--plot", png, "--quiet"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  std::ifstream in(png, std::ios::binary);
  char magic[8] = {};
  in.read(magic, 8);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
}

TEST(PlotLoader, LooksBesideTheProgramThenInItsInstalledLibFolder) {
  const auto paths = plotModuleCandidates("/opt/bondsim/bin/bondsim-cli");
  ASSERT_EQ(paths.size(), 3u);
  EXPECT_EQ(paths[0], "/opt/bondsim/bin/libbondsim_cli_plot.so");
  EXPECT_EQ(paths[1].rfind("/opt/bondsim/lib", 0), 0u) << paths[1];
  EXPECT_TRUE(paths[1].ends_with("/bondsim/libbondsim_cli_plot.so")) << paths[1];
  EXPECT_TRUE(paths[2].ends_with("libbondsim_cli_plot.so")) << paths[2];
}

TEST(PlotLoader, AModuleThatCannotBeLoadedIsAnErrorNamingIt) {
  // the environment's choice is the only one tried; this process has not loaded a module yet
  setenv("BONDSIM_CLI_PLOT_MODULE", "/nonexistent/libplot.so", 1);
  ui::PlotData plot;
  std::string message;
  try {
    savePlotImage(plot, 100, 100, ::testing::TempDir() + "never.png");
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  unsetenv("BONDSIM_CLI_PLOT_MODULE");
  EXPECT_EQ(message,
            "cannot draw plots: the plot module could not be loaded:\n"
            "  /nonexistent/libplot.so: no such file");
}

TEST(CliOptions, InfoTimingsListsEveryCompilerPassWithItsWorkAndThePeakMemory) {
  const std::string file = BONDSIM_SOURCE_DIR "/models/examples/rlc.bgm";
  const CliRun r = run({"info", file, "--timings"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto at = r.out.find("timings (seconds, work = expression nodes walked + matching");
  ASSERT_NE(at, std::string::npos) << r.out;
  std::istringstream lines(r.out.substr(at));
  std::string line;
  std::getline(lines, line);
  std::vector<std::string> names;
  double sum = 0.0, total = -1.0;
  long long work = 0, totalWork = -1;
  while (std::getline(lines, line) && line.find(" s ") != std::string::npos) {
    std::istringstream fields(line);
    double seconds = -1.0;
    std::string unit, name;
    long long w = -1;
    fields >> seconds >> unit >> w;
    std::getline(fields >> std::ws, name);
    EXPECT_GE(seconds, 0.0) << line;
    EXPECT_GE(w, 0) << line;
    if (name == "total") {
      total = seconds;
      totalWork = w;
      break;
    }
    names.push_back(name);
    sum += seconds;
    work += w;
  }
  ASSERT_GE(names.size(), 10u) << r.out;
  EXPECT_EQ(names.front(), "read model files");
  EXPECT_EQ(names[1], "flatten");
  EXPECT_NE(std::find(names.begin(), names.end(), "eliminate trivial equations"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "compile Jacobian"), names.end());
  EXPECT_NEAR(total, sum, 1e-3 + 1e-3 * sum);
  EXPECT_EQ(totalWork, work);
  EXPECT_GT(work, 0);
  std::getline(lines, line);
  EXPECT_EQ(line.rfind("size: ", 0), 0u) << line;
  EXPECT_NE(line.find("flat equations, "), std::string::npos) << line;
  std::getline(lines, line);
  EXPECT_EQ(line.rfind("peak memory: ", 0), 0u) << line;
  EXPECT_NE(line.find(" KiB"), std::string::npos) << line;
}

TEST(CliOptions, InfoTakesJsonOrTimingsNotBoth) {
  const CliRun r =
      run({"info", BONDSIM_SOURCE_DIR "/models/examples/rlc.bgm", "--json", "--timings"});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "bondsim-cli: info takes --json or --timings, not both\n");
}

}  // namespace
}  // namespace bondsim::cli
