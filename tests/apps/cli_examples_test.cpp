// bondsim-cli on every example model, compared with closed-form answers
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "closed_forms.h"
#include "csv_table.h"
#include "run_process.h"

namespace {

using bondsim::testing::maxError;
using bondsim::testing::readCsvTable;
using bondsim::testing::runProcess;
using bondsim::testing::sineResponse;
using bondsim::testing::stepResponse;
using bondsim::testing::Table;

const std::string kModels = std::string(BONDSIM_SOURCE_DIR) + "/models/examples/";

/// Runs a model and returns its table; fails the test on a non-zero exit.
Table run(const std::string& model, std::vector<std::string> extra = {}) {
  // one file per test: ctest runs the tests of this file in parallel
  const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  const std::string csv = std::string(BONDSIM_BINARY_DIR) + "/cli_" + model + "_" + test + ".csv";
  std::vector<std::string> args{"run", kModels + model + ".bgm", "--out", csv, "--quiet"};
  args.insert(args.end(), extra.begin(), extra.end());
  const auto r = runProcess(BONDSIM_CLI, args);
  EXPECT_EQ(r.exitCode, 0) << r.output;
  return readCsvTable(csv);
}

constexpr double kRtol = 1e-6;

TEST(CliExamples, RlcCapacitorVoltageMatchesTheClosedForm) {
  const Table t = run("rlc");
  ASSERT_EQ(t["time"].size(), 601u);  // 0.03 s every 5e-5 s, both ends included
  EXPECT_EQ(t.names.front(), "time");
  // L q'' + R q' + q / C = U0 after t_on; uC = q / C
  const double R = 10, L = 0.01, C = 1e-4, U0 = 1, ton = 0.001;
  // the charge obeys m x'' + b x' + k x = F with m = L, b = R, k = 1/C, F = U0
  const auto q = [&](double x) { return stepResponse(L, R, 1 / C, U0, ton, x); };
  const double err = maxError(t, "uC", [&](double x) { return q(x) / C; });
  EXPECT_LT(err, 10 * kRtol * U0) << err;
  const double qerr = maxError(t, "q", q);
  EXPECT_LT(qerr, 10 * kRtol * C * U0) << qerr;
}

TEST(CliExamples, MassSpringDamperPositionMatchesTheClosedForm) {
  const Table t = run("mass_spring_damper");
  const double m = 1, k = 40, b = 2, F0 = 10;
  const double err = maxError(t, "x", [&](double x) { return stepResponse(m, b, k, F0, 0.1, x); });
  EXPECT_LT(err, 10 * kRtol * F0 / k * 2) << err;  // amplitude: up to twice the static deflection
  // the integrated velocity agrees with the spring's displacement
  EXPECT_LT(
      maxError(t, "x_integrated", [&](double x) { return stepResponse(m, b, k, F0, 0.1, x); }),
      10 * kRtol * F0 / k * 2);
}

TEST(CliExamples, DcMotorSpeedMatchesTheClosedForm) {
  const Table t = run("dc_motor");
  // the gear ties the load to the motor: J = Jm + JL/N^2, b = bm + bL/N^2
  const double U = 12, Ra = 1, La = 0.01, K = 0.05, Jm = 1e-4, bm = 1e-5, N = 10, JL = 0.01,
               bL = 0.001;
  const double J = Jm + JL / (N * N), b = bm + bL / (N * N);
  // La i' = U - Ra i - K w, J w' = K i - b w: eliminate i for w
  // La J w'' + (La b + Ra J) w' + (Ra b + K^2) w = K U
  const auto w = [&](double x) {
    return stepResponse(La * J, La * b + Ra * J, Ra * b + K * K, K * U, 0.01, x);
  };
  const double wFinal = K * U / (Ra * b + K * K);
  EXPECT_LT(maxError(t, "w_motor", w), 10 * kRtol * wFinal);
  EXPECT_LT(maxError(t, "w_load", [&](double x) { return w(x) / N; }), 10 * kRtol * wFinal / N);
}

TEST(CliExamples, HierarchicalVectorModelPassesParametersDown) {
  const Table t = run("hierarchical_vector");
  // A: m1 = 1 (definition default), k = K = 50 (override of 100), b = 1, step F0 = 5 at 0.2 s
  // B: m2 = 2*M = 1, k = 50, b = 0.5 (instance override of 1), F0 sin(3 t)
  const double F0 = 5;
  EXPECT_LT(maxError(t, "x1", [&](double x) { return stepResponse(1, 1, 50, F0, 0.2, x); }),
            10 * kRtol * 2 * F0 / 50);
  const double ampl = F0 / std::sqrt((50 - 9.0) * (50 - 9.0) + 1.5 * 1.5);
  EXPECT_LT(maxError(t, "x2", [&](double x) { return sineResponse(1, 0.5, 50, F0, 3, x); }),
            10 * kRtol * 3 * ampl);
}

TEST(CliExamples, AnOuterSetOverridesTheInstanceValue) {
  // --set M=2 makes m2 = 2*M = 4 inside the library component
  const Table t = run("hierarchical_vector", {"--set", "M=2"});
  const double F0 = 5;
  const double ampl = F0 / std::sqrt((50 - 36.0) * (50 - 36.0) + 1.5 * 1.5);
  EXPECT_LT(maxError(t, "x2", [&](double x) { return sineResponse(4, 0.5, 50, F0, 3, x); }),
            10 * kRtol * 3 * ampl);
}

TEST(CliExamples, DenseDifferenceQuotientsGiveTheSameAnswer) {
  const Table sparse = run("rlc");
  const Table dense = run("rlc", {"--jacobian", "dq-dense"});
  ASSERT_EQ(sparse["uC"].size(), dense["uC"].size());
  double worst = 0.0;
  for (size_t i = 0; i < sparse["uC"].size(); ++i) {
    worst = std::max(worst, std::abs(sparse["uC"][i] - dense["uC"][i]));
  }
  EXPECT_LT(worst, 1e-5);
}

TEST(CliExamples, OutputTimesAreExactlyOnTheGrid) {
  const Table t = run("mass_spring_damper", {"--t-end", "1", "--output-interval", "0.1"});
  ASSERT_EQ(t["time"].size(), 11u);
  for (size_t k = 0; k < 11; ++k) EXPECT_EQ(t["time"][k], k * 0.1) << k;
}

TEST(CliExamples, InfoReportsTheEquationCounts) {
  const auto r = runProcess(BONDSIM_CLI, {"info", kModels + "rlc.bgm"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("equations: 2 differential + 0 algebraic equations"), std::string::npos)
      << r.output;
  const auto j = runProcess(BONDSIM_CLI, {"info", kModels + "rlc.bgm", "--json"});
  EXPECT_NE(j.output.find("\"differential_equations\": 2,"), std::string::npos) << j.output;
  EXPECT_NE(j.output.find("\"outputs\": [\"uC\", \"i\", \"q\"]"), std::string::npos) << j.output;
  EXPECT_NE(j.output.find("\"time_signals\": 0,"), std::string::npos) << j.output;
}

TEST(CliExamples, InfoReportsTheIndexAndTheDifferentiatedEquations) {
  const std::string gear =
      std::string(BONDSIM_SOURCE_DIR) + "/models/examples/derivative_causality/rigid_gear.bgm";
  const auto r = runProcess(BONDSIM_CLI, {"info", gear});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("index: 2 before reduction, 1 after; differentiated: Load: flow of p; "
                          "dummy derivatives: der(Motor.p); in derivative causality: Motor"),
            std::string::npos)
      << r.output;
  const auto j = runProcess(BONDSIM_CLI, {"info", gear, "--json"});
  EXPECT_NE(j.output.find("\"structural_index\": 2,"), std::string::npos) << j.output;
  EXPECT_NE(j.output.find("\"dummy_derivatives\": [\"Motor.p\"],"), std::string::npos) << j.output;
  EXPECT_NE(j.output.find("\"derivative_causality\": [\"Motor\"],"), std::string::npos) << j.output;
  // without reduction the index-2 DAE is left as it is
  const auto off = runProcess(BONDSIM_CLI, {"info", gear, "--no-index-reduction"});
  EXPECT_NE(off.output.find("index: not analysed (--no-index-reduction)"), std::string::npos)
      << off.output;
  const auto rlc = runProcess(BONDSIM_CLI, {"info", kModels + "rlc.bgm"});
  EXPECT_NE(rlc.output.find("index: 1 (no storage element in derivative causality)"),
            std::string::npos)
      << rlc.output;
}

TEST(CliExamples, InfoListsTheAlgebraicLoopAndTheRunSolvesIt) {
  const std::string model = kModels + "algebraic_loop/rl_parallel_load.bgm";
  const auto r = runProcess(BONDSIM_CLI, {"info", model});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  // the coil imposes the current; the two parallel loads are solved together
  EXPECT_NE(r.output.find("algebraic loops: 1: 5 unknowns (J0, LoadA, LoadB)\n"), std::string::npos)
      << r.output;
  const auto j = runProcess(BONDSIM_CLI, {"info", model, "--json"});
  EXPECT_NE(j.output.find("\"algebraic_loops\": [\n    {\"components\": [\"J0\", \"LoadA\", "
                          "\"LoadB\"], \"unknowns\": ["),
            std::string::npos)
      << j.output;
  const auto rlc = runProcess(BONDSIM_CLI, {"info", kModels + "rlc.bgm"});
  EXPECT_NE(rlc.output.find("algebraic loops: none\n"), std::string::npos) << rlc.output;
  // i = U0/Req (1 - exp(-t Req/L)), Req = R1 + R2 R3/(R2 + R3) = 4 Ohm; LoadA takes 2/3 of i
  const std::string csv = std::string(BONDSIM_BINARY_DIR) + "/cli_rl_parallel_load.csv";
  const auto run = runProcess(BONDSIM_CLI, {"run", model, "--out", csv, "--quiet"});
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const Table t = readCsvTable(csv);
  const double U0 = 12, L = 0.02, Req = 2 + 3.0 * 6.0 / 9.0, range = U0 / Req;
  const auto i = [&](double x) { return U0 / Req * (1 - std::exp(-x * Req / L)); };
  EXPECT_LT(maxError(t, "i", i), 10 * 1e-8 * range);
  EXPECT_LT(maxError(t, "iA", [&](double x) { return i(x) * 6.0 / 9.0; }), 10 * 1e-8 * range);
  EXPECT_LT(maxError(t, "u", [&](double x) { return i(x) * 2.0; }), 10 * 1e-8 * range * 2.0);
}

TEST(CliExamples, InfoCountsTheIntegratorsOfTimeAlone) {
  // the Robotino's reference heading integrates a function of t: apart from IDA
  const auto r = runProcess(
      BONDSIM_CLI, {"info", std::string(BONDSIM_SOURCE_DIR) + "/models/robotino/robotino.bgm"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("equations: 18 differential + 102 algebraic equations"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("time alone: 1 integrators whose input reads only t, integrated apart"),
            std::string::npos)
      << r.output;
  const auto j = runProcess(
      BONDSIM_CLI,
      {"info", std::string(BONDSIM_SOURCE_DIR) + "/models/robotino/robotino.bgm", "--json"});
  EXPECT_NE(j.output.find("\"time_signals\": 1,"), std::string::npos) << j.output;
}

TEST(CliExamples, PlotIsAPng) {
  const std::string png = std::string(BONDSIM_BINARY_DIR) + "/cli_rlc_plot.png";
  std::filesystem::remove(png);
  const auto r = runProcess(BONDSIM_CLI, {"run", kModels + "rlc.bgm", "--plot", png, "--quiet"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  std::ifstream in(png, std::ios::binary);
  char magic[8] = {};
  in.read(magic, 8);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
}

TEST(CliErrors, ModelErrorsNameFileLineAndElement) {
  const std::string bad =
      std::string(BONDSIM_SOURCE_DIR) + "/tests/bondgraph/data/malformed_bad_kind.bgm";
  ASSERT_TRUE(std::filesystem::exists(bad));
  const auto r = runProcess(BONDSIM_CLI, {"run", bad});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("malformed_bad_kind.bgm:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("<component"), std::string::npos) << r.output;
}

TEST(CliErrors, UnknownParameterIsRefused) {
  const auto r = runProcess(BONDSIM_CLI, {"run", kModels + "rlc.bgm", "--set", "Nope=3"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("Nope"), std::string::npos) << r.output;
}

TEST(CliErrors, BadOptionsExitWithTwo) {
  auto r = runProcess(BONDSIM_CLI, {"run", kModels + "rlc.bgm", "--rtol", "-1"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find("option --rtol expects a positive number, got '-1'"), std::string::npos);
  r = runProcess(BONDSIM_CLI, {"run"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find("'run' needs a model file"), std::string::npos);
  r = runProcess(BONDSIM_CLI, {"info", "m.bgm", "--jacobian", "x"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find("unknown option '--jacobian' for 'info'"), std::string::npos);
  r = runProcess(BONDSIM_CLI, {"run", kModels + "rlc.bgm", "--jacobian", "sparse"});
  EXPECT_EQ(r.exitCode, 2);
}

TEST(CliErrors, MissingModelFileIsNamed) {
  const auto r = runProcess(BONDSIM_CLI, {"info", "/nonexistent/m.bgm"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("/nonexistent/m.bgm:0: cannot open the file"), std::string::npos)
      << r.output;
}

TEST(CliErrors, ViewerTimeoutMustBePositive) {
  const auto r = runProcess(BONDSIM_CLI, {"run", kModels + "rlc.bgm", "--viewer-timeout", "-1"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find("option --viewer-timeout expects a positive number, got '-1'"),
            std::string::npos)
      << r.output;
}

TEST(CliErrors, PlotOrOutThatCannotBeReplacedIsRefusedBeforeTheRun) {
  const auto dir = std::filesystem::path(BONDSIM_BINARY_DIR) / "test-scratch" / "cli_outputs";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "folder.png");
  const std::string csv = (dir / "r.csv").string();
  auto r = runProcess(BONDSIM_CLI, {"run", kModels + "rlc.bgm", "--out", csv, "--plot",
                                    (dir / "folder.png").string(), "--quiet"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("bondsim-cli: " + (dir / "folder.png").string() +
                          ": refusing to write there: it is a directory"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(csv)) << "the run went ahead";
  r = runProcess(BONDSIM_CLI, {"run", kModels + "rlc.bgm", "--out", "/dev/null", "--quiet"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("bondsim-cli: /dev/null: refusing to write there: it is a device"),
            std::string::npos)
      << r.output;
  EXPECT_TRUE(std::filesystem::is_character_file("/dev/null"));
}

}  // namespace
