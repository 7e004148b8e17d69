// bondsim-cli run --change TIME:NAME=VALUE: a live parameter stepped mid-run (the first-order lag
// of tests/apps/data/live_lag.bgm against its closed form), its CSV column, its report line and
// the errors that name the option
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "csv_table.h"
#include "run_process.h"
#include "test_files.h"

namespace {

using bondsim::testing::readCsvCells;
using bondsim::testing::readCsvTable;
using bondsim::testing::runProcess;
using bondsim::testing::scratchFile;

const std::string kLag = BONDSIM_SOURCE_DIR "/tests/apps/data/live_lag.bgm";

TEST(CliChange, AStepOfTheSourceFollowsTheClosedFormAndIsLogged) {
  const std::string csv = scratchFile(BONDSIM_BINARY_DIR, "cli_change_lag.csv");
  const auto r = runProcess(
      BONDSIM_CLI, {"run", kLag, "--change", "0.6:U=5", "--change", "1.5:R=0.25", "--out", csv});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("bondsim-cli: at t = 0.6 s: U = 5 (was 2)\n"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("bondsim-cli: at t = 1.5 s: R = 0.25 (was 0.5)\n"), std::string::npos)
      << r.output;
  const auto cells = readCsvCells(csv);
  ASSERT_FALSE(cells.empty());
  EXPECT_EQ(cells.front(), (std::vector<std::string>{"time", "q", "live.U", "live.R"}));
  const auto table = readCsvTable(csv);
  const auto& time = table["time"];
  ASSERT_EQ(time.size(), 41u);
  const double C = 0.4, tc = 0.6, td = 1.5;
  const double qc = C * 2.0 * (1 - std::exp(-tc / (0.5 * C)));
  const double qd = C * 5.0 + (qc - C * 5.0) * std::exp(-(td - tc) / (0.5 * C));
  for (std::size_t i = 0; i < time.size(); ++i) {
    const double t = time[i];
    // the row at a change's time holds the values before it
    const bool afterU = t > tc + 1e-9, afterR = t > td + 1e-9;
    EXPECT_EQ(table["live.U"][i], afterU ? 5.0 : 2.0) << t;
    EXPECT_EQ(table["live.R"][i], afterR ? 0.25 : 0.5) << t;
    const double exact = !afterU   ? C * 2.0 * (1 - std::exp(-t / (0.5 * C)))
                         : !afterR ? C * 5.0 + (qc - C * 5.0) * std::exp(-(t - tc) / (0.5 * C))
                                   : C * 5.0 + (qd - C * 5.0) * std::exp(-(t - td) / (0.25 * C));
    EXPECT_NEAR(table["q"][i], exact, 1e-6 * C * 5.0) << "q at t = " << t;
  }
}

struct BadChange {
  std::vector<std::string> args;
  std::string message;
};

TEST(CliChange, BadChangesAreRefusedNamingTheOption) {
  const std::vector<BadChange> cases = {
      {{"x:U=1"}, "bondsim-cli: --change 'x:U=1': the time 'x' is not a number of seconds\n"},
      {{"1:U=x"}, "bondsim-cli: --change '1:U=x': the value 'x' is not a finite number\n"},
      {{"1:U=nan"}, "bondsim-cli: --change '1:U=nan': the value 'nan' is not a finite number\n"},
      {{"1U=2"}, "bondsim-cli: --change expects TIME:NAME=VALUE, got '1U=2'\n"},
      {{"1:=2"}, "bondsim-cli: --change expects TIME:NAME=VALUE, got '1:=2'\n"},
      {{"3:U=1"}, "bondsim-cli: --change '3:U=1': the time 3 s is after the run's end at 2 s\n"},
      {{"1:Nope=1"}, "bondsim-cli: --change: " + kLag + ":0: unknown live parameter 'Nope'\n"},
      {{"1:q0=1"},
       "bondsim-cli: --change: " + kLag +
           ":21: <component name=\"C1\">: property 'q0' needs a number fixed before the run, so "
           "parameter 'q0' cannot be live\n"},
  };
  for (const auto& c : cases) {
    const std::string csv = scratchFile(BONDSIM_BINARY_DIR, "cli_change_bad.csv");
    std::vector<std::string> args{"run", kLag, "--out", csv};
    for (const auto& a : c.args) {
      args.push_back("--change");
      args.push_back(a);
    }
    const auto r = runProcess(BONDSIM_CLI, args);
    EXPECT_NE(r.exitCode, 0) << c.args[0];
    EXPECT_NE(r.output.find(c.message), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(csv)) << c.args[0];
  }
}

}  // namespace
