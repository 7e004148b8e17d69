// the pieces of `bondsim-cli sweep` and `collect`: grids, draws, the manifest, metrics
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "collect_command.h"
#include "run_metric.h"
#include "sweep_command.h"
#include "sweep_manifest.h"
#include "sweep_spec.h"

namespace {

using namespace bondsim::cli;
namespace fs = std::filesystem;

TEST(SweepGrid, ARangeHoldsBothEnds) {
  GridAxis axis;
  ASSERT_EQ(parseGrid("Kp=1:10:10", axis), std::nullopt);
  EXPECT_EQ(axis.name, "Kp");
  ASSERT_EQ(axis.values.size(), 10u);
  for (int k = 0; k < 10; ++k) EXPECT_DOUBLE_EQ(axis.values[k], 1.0 + k) << k;
  ASSERT_EQ(parseGrid("Motor.Ki=100,1000", axis), std::nullopt);
  EXPECT_EQ(axis.name, "Motor.Ki");
  EXPECT_EQ(axis.values, (std::vector<double>{100, 1000}));
}

TEST(SweepGrid, BadGridsAreRefusedWithTheirText) {
  GridAxis axis;
  for (const char* bad : {"Kp", "=1,2", "Kp=1:10", "Kp=1:10:0", "Kp=1,x", "Kp=1:2:3:4", "2x=1",
                          "Kp=1,,2", "Kp=1:5:1"}) {
    const auto error = parseGrid(bad, axis);
    ASSERT_TRUE(error.has_value()) << bad;
    EXPECT_NE(error->find(std::string("'") + bad + "'"), std::string::npos) << *error;
  }
}

TEST(SweepRandom, NormalAndUniformDraws) {
  RandomParameter r;
  ASSERT_EQ(parseRandom("Jm=normal(1e-5,1e-6)", r), std::nullopt);
  EXPECT_TRUE(r.normal);
  EXPECT_EQ(r.a, 1e-5);
  EXPECT_EQ(r.b, 1e-6);
  ASSERT_EQ(parseRandom("b=uniform(1,2)", r), std::nullopt);
  EXPECT_FALSE(r.normal);
  EXPECT_NE(parseRandom("b=uniform(2,1)", r)->find("LO < HI"), std::string::npos);
  EXPECT_NE(parseRandom("b=normal(1,0)", r)->find("positive"), std::string::npos);
  EXPECT_NE(parseRandom("b=poisson(1)", r)->find("'b=poisson(1)'"), std::string::npos);
}

TEST(SweepExpand, TheFirstAxisVariesSlowest) {
  const std::vector<GridAxis> grid{{"a", {1, 2}}, {"b", {10, 20, 30}}};
  const auto runs = expandSweep(grid, {}, 7, 1);  // no random parameters: one sample each
  ASSERT_EQ(runs.size(), 6u);
  EXPECT_EQ(runs[0].id, "r0001");
  EXPECT_EQ(runs[5].id, "r0006");
  EXPECT_EQ(manifestLine(runs[0]), "r0001 --set a=1 --set b=10");
  EXPECT_EQ(manifestLine(runs[2]), "r0003 --set a=1 --set b=30");
  EXPECT_EQ(manifestLine(runs[3]), "r0004 --set a=2 --set b=10");
}

TEST(SweepExpand, DrawsFollowTheSeedAndTheDistribution) {
  const std::vector<RandomParameter> random{{"J", true, 5.0, 0.5}, {"c", false, 2.0, 3.0}};
  const auto a = expandSweep({{"k", {1, 2}}}, random, 2000, 42);
  const auto b = expandSweep({{"k", {1, 2}}}, random, 2000, 42);
  const auto c = expandSweep({{"k", {1, 2}}}, random, 2000, 43);
  ASSERT_EQ(a.size(), 4000u);
  EXPECT_EQ(a.back().id, "r4000");
  double sum = 0, sq = 0;
  bool same = true, differs = false;
  for (size_t i = 0; i < a.size(); ++i) {
    const double j = a[i].sets[1].second;
    sum += j;
    sq += j * j;
    EXPECT_GE(a[i].sets[2].second, 2.0);
    EXPECT_LT(a[i].sets[2].second, 3.0);
    same = same && manifestLine(a[i]) == manifestLine(b[i]);
    differs = differs || manifestLine(a[i]) != manifestLine(c[i]);
  }
  EXPECT_TRUE(same);
  EXPECT_TRUE(differs);
  const double mean = sum / 4000, sd = std::sqrt(sq / 4000 - mean * mean);
  // the sample mean is within 4 standard errors of 5, the deviation within 10 % of 0.5
  EXPECT_NEAR(mean, 5.0, 4 * 0.5 / std::sqrt(4000.0));
  EXPECT_NEAR(sd, 0.5, 0.05);
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(BONDSIM_BINARY_DIR) / "sweep-unit" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(SweepManifest, ReadsBackExactly) {
  const fs::path file = scratch("roundtrip") / "manifest.txt";
  const std::vector<SweepRun> runs{{"r1", {{"a", 0.1}, {"M.b", -1e-300}}}, {"r2", {}}};
  writeManifest(file, runs);
  const auto back = readManifest(file);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].sets, runs[0].sets);
  EXPECT_EQ(back[1].id, "r2");
}

TEST(SweepManifest, MalformedLinesNameFileAndLine) {
  const fs::path file = scratch("malformed") / "malformed_manifest.txt";
  std::ofstream(file) << "r1 --set a=1\nr2 --set a=x\n";
  try {
    readManifest(file);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("malformed_manifest.txt:2: expected --set NAME=VALUE"),
              std::string::npos)
        << e.what();
  }
}

TEST(SweepOptions, ErrorsNameTheProblem) {
  const auto error = [](std::vector<std::string> args) {
    SweepOptions o;
    return parseSweepOptions(args, o).value_or("");
  };
  EXPECT_EQ(error({"m.bgm", "--grid", "a=1,2"}), "'sweep' needs --out DIR");
  EXPECT_EQ(error({"m.bgm", "--out", "d"}), "'sweep' needs a --grid or a --random");
  EXPECT_EQ(error({"m.bgm", "--out", "d", "--grid", "a=1", "--grid", "a=2"}),
            "parameter 'a' is swept twice");
  EXPECT_EQ(error({"m.bgm", "--out", "d", "--grid", "a=1", "--jobs", "0"}),
            "option --jobs expects a whole number of at least 1, got '0'");
  EXPECT_NE(error({"--resume", "--out", "d", "--grid", "a=1"}).find("--resume takes"),
            std::string::npos);
  SweepOptions o;
  ASSERT_EQ(parseSweepOptions({"m.bgm", "--out", "d", "--grid", "a=1", "--", "--t-end", "2"}, o),
            std::nullopt);
  EXPECT_EQ(o.runArgs, (std::vector<std::string>{"--t-end", "2"}));
}

TEST(SweepScripts, RunScriptQuotesPathsForBash) {
  const SweepSetup setup{"/tmp/a b", "/opt/it's/bondsim-cli", "/m/x.bgm", {"--t-end", "1 2"}};
  const std::string script = runScript(setup);
  EXPECT_NE(script.find("dir='/tmp/a b'"), std::string::npos) << script;
  EXPECT_NE(script.find("'/opt/it'\\''s/bondsim-cli' run '/m/x.bgm'"), std::string::npos) << script;
  EXPECT_NE(script.find("'--t-end' '1 2' --out"), std::string::npos) << script;
  const std::string slurm = slurmScript(setup, 20, 4);
  EXPECT_NE(slurm.find("#SBATCH --array=1-20%4\n"), std::string::npos) << slurm;
}

ResultTable ramp() {
  // x = 2 t and y = t^2 at t = 0, 0.5, 1
  return {{"time", "x", "y"}, {{0, 0, 0}, {0.5, 1, 0.25}, {1, 2, 1}}};
}

TEST(RunMetrics, AggregatesOverTheRows) {
  const ResultTable t = ramp();
  EXPECT_DOUBLE_EQ(RunMetric("max(abs(x-3))").evaluate(t), 3.0);
  EXPECT_DOUBLE_EQ(RunMetric("min(x-y)").evaluate(t), 0.0);
  EXPECT_DOUBLE_EQ(RunMetric("mean(x)").evaluate(t), 1.0);
  EXPECT_DOUBLE_EQ(RunMetric("final(y)").evaluate(t), 1.0);
  EXPECT_DOUBLE_EQ(RunMetric("initial(x+1)").evaluate(t), 1.0);
  EXPECT_DOUBLE_EQ(RunMetric("rms(x)").evaluate(t), std::sqrt(5.0 / 3.0));
  // trapezoids: 0.5 * (0 + 1) / 2 + 0.5 * (1 + 2) / 2 = 1 (the exact integral of 2 t)
  EXPECT_DOUBLE_EQ(RunMetric("integral(x)").evaluate(t), 1.0);
}

TEST(RunMetrics, ErrorsNameTheMetricAndTheColumn) {
  try {
    RunMetric("max(z)").evaluate(ramp());
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "--metric 'max(z)': the results have no column 'z'");
  }
  EXPECT_THROW(RunMetric("median(x)"), std::runtime_error);
  EXPECT_THROW(RunMetric("max(x"), std::runtime_error);
  EXPECT_THROW(RunMetric("max(x+)"), std::runtime_error);
}

TEST(RunMetrics, MalformedTablesNameFileAndLine) {
  const fs::path file = scratch("table") / "malformed_run.csv";
  std::ofstream(file) << "time,x\n0,1\n0.5,1,2\n";
  try {
    readResultTable(file.string());
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("malformed_run.csv:3: 3 cells, the header has 2"),
              std::string::npos)
        << e.what();
  }
}

TEST(CollectOptions, NeedsAFolderAndAMetric) {
  CollectOptions o;
  EXPECT_EQ(parseCollectOptions({"--metric", "max(x)"}, o), "'collect' needs a sweep folder");
  CollectOptions p;
  EXPECT_EQ(parseCollectOptions({"dir"}, p), "'collect' needs at least one --metric");
}

}  // namespace
