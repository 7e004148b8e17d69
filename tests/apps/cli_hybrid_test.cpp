// bondsim-cli on discontinuous models: event rows, and a chattering model that stops with a
// message naming the operation and its component, a non-zero exit and the rows computed so far
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "run_process.h"
#include "test_files.h"

namespace {

using bondsim::testing::readCsvCells;
using bondsim::testing::runProcess;
using bondsim::testing::scratchFile;

TEST(CliHybrid, EventRowsShowTheValuesBeforeAndAfterTheEvent) {
  // the mass stops at t = 0.75, an output time: the friction drops from Fc = 4 to 0 there
  const std::string csv = scratchFile(BONDSIM_BINARY_DIR, "cli_hybrid_event_rows.csv");
  const auto r = runProcess(
      BONDSIM_CLI, {"run", BONDSIM_SOURCE_DIR "/models/examples/hybrid/coulomb_friction.bgm",
                    "--event-rows", "--out", csv, "--quiet"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto rows = readCsvCells(csv);
  ASSERT_EQ(rows.size(), 1u + 201u + 1u);  // header, the grid, one more row at the event
  const auto& header = rows.front();
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const std::size_t friction = column("friction");
  ASSERT_LT(friction, header.size());
  std::vector<std::string> atEvent;
  for (const auto& row : rows) {
    if (row[0] == "0.75") atEvent.push_back(row[friction]);
  }
  EXPECT_EQ(atEvent, (std::vector<std::string>{"4", "0"}));
}

TEST(CliHybrid, AChatteringModelStopsNamingTheOperationAndKeepsItsRows) {
  const std::string csv = scratchFile(BONDSIM_BINARY_DIR, "cli_hybrid_chattering.csv");
  std::filesystem::remove(csv);
  std::filesystem::remove(csv + ".partial");
  const auto r = runProcess(
      BONDSIM_CLI, {"run", BONDSIM_SOURCE_DIR "/tests/apps/data/malformed_chattering_friction.bgm",
                    "--out", csv});
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("the mode of 'sign(Friction.f)' of component 'Friction' chatters"),
            std::string::npos)
      << r.output;
  // it decelerates at (Fc - F0) / m = 1 m/s^2 and stops at t = 1.5 s
  EXPECT_NE(r.output.find("event at t = 1.5"), std::string::npos) << r.output;
  // the rows up to the failure are kept beside the requested file, which is not written
  EXPECT_FALSE(std::filesystem::exists(csv));
  const auto rows = readCsvCells(csv + ".partial");
  ASSERT_EQ(rows.size(), 1u + 150u);  // t = 0, 0.01, ..., 1.49
  EXPECT_EQ(rows[1][0], "0");
  EXPECT_EQ(rows.back()[0], "1.49");
}

}  // namespace
