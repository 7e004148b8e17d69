// bondsim-cli on a model whose output turns NaN: the run stops there with a message naming the
// output and the time, a non-zero exit and the rows before it; --allow-nonfinite runs on
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "run_process.h"
#include "test_files.h"

namespace {

using bondsim::testing::readText;
using bondsim::testing::runProcess;
using bondsim::testing::scratchFile;

const std::string kModel = BONDSIM_SOURCE_DIR "/tests/apps/data/malformed_nan_output.bgm";

// the lines of a text file
std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (std::size_t end; (end = text.find('\n', start)) != std::string::npos; start = end + 1)
    out.push_back(text.substr(start, end - start));
  return out;
}

TEST(CliNonfinite, ANanOutputStopsTheRunNamingTheOutputAndTheTime) {
  const std::string csv = scratchFile(BONDSIM_BINARY_DIR, "cli_nonfinite_stop.csv");
  const auto r = runProcess(BONDSIM_CLI, {"run", kModel, "--out", csv, "--quiet"});
  EXPECT_EQ(r.exitCode, 1) << r.output;
  // sqrt(c - t) with c = 0.255: the row at t = 0.26 is the first with a NaN
  EXPECT_NE(r.output.find("bondsim-cli: the run stopped: output 'root' is nan at t = 0.26 s "
                          "(--allow-nonfinite runs on)"),
            std::string::npos)
      << r.output;
  // the requested file is not written; the rows before the failure are kept beside it
  EXPECT_FALSE(std::filesystem::exists(csv));
  const auto rows = lines(readText(csv + ".partial"));
  ASSERT_EQ(rows.size(), 1u + 26u) << readText(csv + ".partial");  // header, t = 0 .. 0.25
  EXPECT_EQ(rows.front(), "time,x,root");
  EXPECT_EQ(rows.back().substr(0, 5), "0.25,");
  for (const auto& row : rows) EXPECT_EQ(row.find("nan"), std::string::npos) << row;
}

TEST(CliNonfinite, AllowNonfiniteRunsToTheEndWithTheNanInTheFile) {
  const std::string csv = scratchFile(BONDSIM_BINARY_DIR, "cli_nonfinite_allowed.csv");
  const auto r =
      runProcess(BONDSIM_CLI, {"run", kModel, "--out", csv, "--quiet", "--allow-nonfinite"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto rows = lines(readText(csv));
  ASSERT_EQ(rows.size(), 1u + 101u);  // header, t = 0 .. 1
  EXPECT_EQ(rows[27].substr(0, 5), "0.26,");
  EXPECT_EQ(rows[27].substr(rows[27].size() - 4), ",nan") << rows[27];
  EXPECT_EQ(rows.back().substr(0, 2), "1,");
}

const std::string kQuadrature = BONDSIM_SOURCE_DIR "/tests/apps/data/malformed_nan_quadrature.bgm";

// the count in "..., N quadrature evaluations, ..." of the run's summary (-1: none)
long quadratureEvaluations(const std::string& output) {
  const std::size_t end = output.find(" quadrature evaluations");
  if (end == std::string::npos) return -1;
  const std::size_t start = output.rfind(' ', end - 1) + 1;
  return std::stol(output.substr(start, end - start));
}

TEST(CliNonfinite, ANanQuadratureRateStopsAtOnceNamingTheIntegrator) {
  // before the stop, each step bisected to the depth limit: 0.1 s took 39 M evaluations
  const std::string csv = scratchFile(BONDSIM_BINARY_DIR, "cli_nonfinite_quadrature.csv");
  const auto r = runProcess(BONDSIM_CLI, {"run", kQuadrature, "--out", csv});
  EXPECT_EQ(r.exitCode, 1) << r.output;
  // sqrt(c - t) with c = 0.055 inside the step that passes it
  EXPECT_NE(r.output.find("bondsim-cli: the run stopped: the rate of quadrature 'Heat.y' is nan "
                          "at t = 0.05"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("(--allow-nonfinite runs on)"), std::string::npos) << r.output;
  const auto rows = lines(readText(csv + ".partial"));
  EXPECT_EQ(rows.size(), 1u + 6u);  // header, t = 0 .. 0.05
}

TEST(CliNonfinite, AnAllowedNanQuadratureRateIsNotBisected) {
  const std::string csv = scratchFile(BONDSIM_BINARY_DIR, "cli_nonfinite_quadrature_allowed.csv");
  const auto r = runProcess(BONDSIM_CLI, {"run", kQuadrature, "--out", csv, "--allow-nonfinite"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const long evaluations = quadratureEvaluations(r.output);
  EXPECT_GT(evaluations, 0) << r.output;
  EXPECT_LT(evaluations, 10000) << r.output;
  const auto rows = lines(readText(csv));
  ASSERT_EQ(rows.size(), 1u + 11u);
  EXPECT_EQ(rows.back().substr(rows.back().size() - 4), ",nan") << rows.back();
}

}  // namespace
