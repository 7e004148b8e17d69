#include "example_run.h"

#include <gtest/gtest.h>

#include <bondsim/bondgraph/model_io.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace bondsim::models::test {

std::vector<double> ExampleRun::column(const std::string& name) const {
  const auto it = std::find(names.begin(), names.end(), name);
  EXPECT_NE(it, names.end()) << name;
  std::vector<double> out;
  if (it == names.end()) return out;
  const auto k = static_cast<std::size_t>(it - names.begin());
  for (const auto& row : outputs) out.push_back(row[k]);
  return out;
}

ExampleRun runExample(const std::string& file, bool eliminate, double endTime) {
  const bondgraph::Model model =
      bondgraph::readModelFile(std::string(BONDSIM_SOURCE_DIR) + "/models/examples/" + file);
  dae::CompileOptions compile;
  compile.eliminateTrivialEquations = eliminate;
  const dae::CompiledModel compiled = dae::compileModel(model, compile);
  ExampleRun run;
  run.names = compiled.outputNames();
  run.info = compiled.info();
  dae::SolverOptions options = dae::solverOptionsFor(model);
  if (endTime > 0.0) options.endTime = endTime;
  run.rtol = options.relativeTolerance;
  run.suppressAlgebraic = options.suppressAlgebraicErrorTest;
  run.result = dae::simulate(compiled, options, [&](const dae::OutputRow& row) {
    run.time.push_back(row.time);
    run.outputs.push_back(row.outputs);
    return true;
  });
  return run;
}

namespace {

void expectClose(const ExampleRun& run, const std::string& name, const std::vector<double>& y,
                 const std::function<double(std::size_t)>& exact, double range) {
  ASSERT_EQ(y.size(), run.time.size());
  const double tolerance = 10 * run.rtol * range;
  double worst = 0.0;
  double at = 0.0, value = 0.0, expected = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    const double error = std::abs(y[i] - exact(i));
    if (!(error <= worst)) {
      worst = error;
      at = run.time[i];
      value = y[i];
      expected = exact(i);
    }
  }
  EXPECT_LE(worst, tolerance) << name << ": worst error at t = " << at << ": " << value << " where "
                              << expected << " is exact";
  std::printf("  %-8s worst error %.3g (bound %.3g) at t = %.6g\n", name.c_str(), worst, tolerance,
              at);
}

}  // namespace

void expectFollows(const ExampleRun& run, const std::string& name,
                   const std::function<double(double)>& exact, double range) {
  expectClose(
      run, name, run.column(name), [&](std::size_t i) { return exact(run.time[i]); }, range);
}

void expectFollowsRows(const ExampleRun& run, const std::string& name,
                       const std::function<double(std::size_t)>& exact) {
  const std::vector<double> y = run.column(name);
  const auto [lo, hi] = std::minmax_element(y.begin(), y.end());
  expectClose(run, name, y, exact, y.empty() ? 0.0 : *hi - *lo);
}

}  // namespace bondsim::models::test
