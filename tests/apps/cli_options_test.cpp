#include "cli_options.h"

#include <gtest/gtest.h>

#include <sstream>

#include "run_process.h"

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

}  // namespace
}  // namespace bondsim::cli
