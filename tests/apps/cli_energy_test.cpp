// bondsim-cli run --energy as a process: the energy columns after the outputs of the CSV, written
// with '.' in a German locale, the balance on stderr, and a non-conservative TF named there
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "run_process.h"
#include "test_files.h"

namespace {

using bondsim::testing::readCsvCells;
using bondsim::testing::runProcess;
using bondsim::testing::scratchFile;

TEST(CliEnergy, TheRlcWritesItsEnergyColumnsAfterItsOutputsAndTheBalance) {
  const std::string csv = scratchFile(BONDSIM_BINARY_DIR, "cli_energy_rlc.csv");
  ::setenv("LC_ALL", "de_DE.UTF-8", 1);  // a decimal comma where installed: the CSV keeps '.'
  const auto r = runProcess(BONDSIM_CLI, {"run", BONDSIM_SOURCE_DIR "/models/examples/rlc.bgm",
                                          "--energy", "--out", csv});
  ::unsetenv("LC_ALL");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("bondsim-cli: energy: residual "), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("does not conserve power"), std::string::npos) << r.output;
  const auto rows = readCsvCells(csv);
  ASSERT_EQ(rows.size(), 1u + 601u);
  const std::vector<std::string> expected{"time",
                                          "Plot.uC",
                                          "Plot.i",
                                          "uC",
                                          "i",
                                          "q",
                                          "J.P",
                                          "J.E_net",
                                          "J.E_through",
                                          "U.P",
                                          "U.E_supplied",
                                          "R1.P",
                                          "R1.E_diss",
                                          "L1.P",
                                          "L1.E_stored",
                                          "Z.P",
                                          "Z.E_net",
                                          "Z.E_through",
                                          "C1.P",
                                          "C1.E_stored",
                                          "energy.stored",
                                          "energy.supplied",
                                          "energy.dissipated",
                                          "energy.throughput",
                                          "energy.residual"};
  EXPECT_EQ(rows.front(), expected);
  const auto at = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(expected.begin(), expected.end(), name) -
                                    expected.begin());
  };
  const auto& last = rows.back();
  ASSERT_EQ(last.size(), expected.size());
  for (const auto& cell : last) EXPECT_EQ(cell.find(';'), std::string::npos) << cell;
  // the step of 1 V has charged 1e-4 F: 1e-4 J supplied, half stored, half dissipated
  const double supplied = std::stod(last[at("energy.supplied")]);
  const double stored = std::stod(last[at("C1.E_stored")]);
  const double q = std::stod(last[at("q")]);
  EXPECT_NEAR(supplied, 1e-4, 1e-7);
  EXPECT_NEAR(stored, q * q / (2.0 * 1e-4), 1e-9);
  EXPECT_LE(std::abs(std::stod(last[at("energy.residual")])),
            1e-6 * std::stod(last[at("energy.throughput")]));
}

TEST(CliEnergy, ANonConservativeTransformerIsNamedOnStderr) {
  const auto r =
      runProcess(BONDSIM_CLI,
                 {"run", BONDSIM_SOURCE_DIR "/tests/dae/data/malformed_energy_tf.bgm", "--energy"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("(relative 0.111111)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("; T does not conserve power: -0.500248 J went into it of 4.50223 J "
                          "through its ports"),
            std::string::npos)
      << r.output;
}

TEST(CliEnergy, InfoRefusesTheRunOnlyOption) {
  const auto r =
      runProcess(BONDSIM_CLI, {"info", BONDSIM_SOURCE_DIR "/models/examples/rlc.bgm", "--energy"});
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("bondsim-cli: unknown option '--energy' for 'info' (see --help)"),
            std::string::npos)
      << r.output;
}

}  // namespace
