// the models of models/examples/derivative_causality (index 2, reduced by the compiler) against
// closed forms and minimal-coordinate references integrated here by classical Runge-Kutta, at the
// files' own tolerances (rtol 1e-8) and without suppress-alg, with elimination on and off; the
// pendulum's constraint over 100 periods
#include <gtest/gtest.h>

#include <bondsim/bondgraph/model_io.h>
#include <bondsim/dae/compiled_model.h>
#include <bondsim/dae/simulation.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace bondsim::models::test {
namespace {

struct ExampleRun {
  std::vector<std::string> names;
  std::vector<double> time;
  std::vector<std::vector<double>> outputs;
  dae::ModelInfo info;
  double rtol = 0.0;

  std::vector<double> column(const std::string& name) const {
    const auto it = std::find(names.begin(), names.end(), name);
    EXPECT_NE(it, names.end()) << name;
    std::vector<double> out;
    if (it == names.end()) return out;
    const auto k = static_cast<std::size_t>(it - names.begin());
    for (const auto& row : outputs) out.push_back(row[k]);
    return out;
  }
};

ExampleRun runExample(const std::string& file, bool eliminate, double endTime = 0.0) {
  const bondgraph::Model model = bondgraph::readModelFile(
      std::string(BONDSIM_SOURCE_DIR) + "/models/examples/derivative_causality/" + file);
  dae::CompileOptions compile;
  compile.eliminateTrivialEquations = eliminate;
  const dae::CompiledModel compiled = dae::compileModel(model, compile);
  ExampleRun run;
  run.names = compiled.outputNames();
  run.info = compiled.info();
  dae::SolverOptions options = dae::solverOptionsFor(model);
  EXPECT_FALSE(options.suppressAlgebraicErrorTest) << file;
  if (endTime > 0.0) options.endTime = endTime;
  run.rtol = options.relativeTolerance;
  dae::simulate(compiled, options, [&](const dae::OutputRow& row) {
    run.time.push_back(row.time);
    run.outputs.push_back(row.outputs);
    return true;
  });
  return run;
}

// the column against `exact` at every row, within 10 rtol of the column's range
void expectFollows(const ExampleRun& run, const std::string& name,
                   const std::function<double(std::size_t)>& exact) {
  const std::vector<double> v = run.column(name);
  ASSERT_EQ(v.size(), run.time.size());
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  const double bound = 10.0 * run.rtol * (*hi - *lo);
  double worst = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) worst = std::max(worst, std::abs(v[i] - exact(i)));
  EXPECT_LE(worst, bound) << name;
  std::printf("  %-6s worst error %.3g (bound %.3g)\n", name.c_str(), worst, bound);
}

// classical Runge-Kutta on (theta, omega), theta'' = accel(theta, omega), sampled at `times`
std::vector<std::array<double, 2>> minimalCoordinates(
    double theta0, const std::function<double(double, double)>& accel,
    const std::vector<double>& times) {
  std::vector<std::array<double, 2>> out;
  std::array<double, 2> y{theta0, 0.0};
  double t = 0.0;
  const auto f = [&](const std::array<double, 2>& s) {
    return std::array<double, 2>{s[1], accel(s[0], s[1])};
  };
  for (const double target : times) {
    while (t < target - 1e-12) {
      const double h = std::min(1e-4, target - t);
      const auto k1 = f(y);
      const auto k2 = f({y[0] + h / 2 * k1[0], y[1] + h / 2 * k1[1]});
      const auto k3 = f({y[0] + h / 2 * k2[0], y[1] + h / 2 * k2[1]});
      const auto k4 = f({y[0] + h * k3[0], y[1] + h * k3[1]});
      for (int i = 0; i < 2; ++i) y[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
      t += h;
    }
    out.push_back(y);
  }
  return out;
}

class DerivativeCausality : public ::testing::TestWithParam<bool> {};

TEST_P(DerivativeCausality, RigidGearFollowsTheCombinedInertia) {
  const ExampleRun run = runExample("rigid_gear.bgm", GetParam());
  EXPECT_EQ(run.info.structuralIndex, 2u);
  EXPECT_EQ(run.info.dummyDerivatives, (std::vector<std::string>{"Motor.p"}));
  // (m1 + n^2 m2) v1' = F - n^2 b v1 from rest
  const double F = 2, m1 = 1, m2 = 0.5, n = 3, b = 0.4;
  const double vEnd = F / (n * n * b), tau = (m1 + n * n * m2) / (n * n * b);
  const auto v1 = [&](std::size_t i) { return vEnd * (1 - std::exp(-run.time[i] / tau)); };
  expectFollows(run, "p1", [&](std::size_t i) { return m1 * v1(i); });
  expectFollows(run, "p2", [&](std::size_t i) { return m2 * n * v1(i); });
  expectFollows(run, "v2", [&](std::size_t i) { return n * v1(i); });
}

TEST_P(DerivativeCausality, PendulumOfTwoMassesFollowsItsAngle) {
  const ExampleRun run = runExample("pendulum.bgm", GetParam());
  EXPECT_EQ(run.info.structuralIndex, 2u);
  // the bob's two masses leave the states, the angle and the hub stay
  EXPECT_EQ(run.info.dummyDerivatives, (std::vector<std::string>{"MassX.p", "MassY.p"}));
  const double m = 0.8, l = 0.6, J = 0.05, g = 9.81;
  const auto exact = minimalCoordinates(
      1.2, [&](double th, double) { return -m * g * l * std::sin(th) / (J + m * l * l); },
      run.time);
  expectFollows(run, "theta", [&](std::size_t i) { return exact[i][0]; });
  expectFollows(run, "omega", [&](std::size_t i) { return exact[i][1]; });
  expectFollows(run, "px",
                [&](std::size_t i) { return m * l * std::cos(exact[i][0]) * exact[i][1]; });
  expectFollows(run, "py",
                [&](std::size_t i) { return m * l * std::sin(exact[i][0]) * exact[i][1]; });
}

TEST_P(DerivativeCausality, SliderCrankFollowsItsCrankAngle) {
  const ExampleRun run = runExample("slider_crank.bgm", GetParam());
  EXPECT_EQ(run.info.structuralIndex, 2u);
  EXPECT_EQ(run.info.dummyDerivatives, (std::vector<std::string>{"Slider.p"}));
  // Lagrange in theta: (J + m k^2) omega' + m k k' omega^2 = T - b k^2 omega, k = dx/dtheta
  const double T = 0.05, J = 0.01, m = 0.5, b = 1, r = 0.1, L = 0.3;
  const auto k = [&](double th) {
    const double s = std::sin(th), c = std::cos(th), D = std::sqrt(L * L - r * r * s * s);
    return -r * s - r * r * s * c / D;
  };
  const auto dk = [&](double th) {
    const double s = std::sin(th), c = std::cos(th), D = std::sqrt(L * L - r * r * s * s);
    return -r * c - r * r * (c * c - s * s) / D - std::pow(r, 4) * s * s * c * c / (D * D * D);
  };
  const auto exact = minimalCoordinates(
      0.0,
      [&](double th, double w) {
        return (T - b * k(th) * k(th) * w - m * k(th) * dk(th) * w * w) / (J + m * k(th) * k(th));
      },
      run.time);
  expectFollows(run, "theta", [&](std::size_t i) { return exact[i][0]; });
  expectFollows(run, "omega", [&](std::size_t i) { return exact[i][1]; });
  expectFollows(run, "p", [&](std::size_t i) { return m * k(exact[i][0]) * exact[i][1]; });
}

INSTANTIATE_TEST_SUITE_P(Elimination, DerivativeCausality, ::testing::Values(false, true),
                         [](const auto& info) {
                           return info.param ? "eliminated" : "not_eliminated";
                         });

TEST(DerivativeCausality, PendulumKeepsItsConstraintOver100Periods) {
  // the hidden constraint stays in the reduced DAE: no drift, px = m l cos(theta) omega
  const double m = 0.8, l = 0.6, J = 0.05, g = 9.81;
  const double period = 2 * std::acos(-1.0) * std::sqrt((J + m * l * l) / (m * g * l));  // small
  const ExampleRun run = runExample("pendulum.bgm", true, 100 * period);
  const auto theta = run.column("theta"), omega = run.column("omega"), px = run.column("px"),
             py = run.column("py");
  double worst = 0.0;
  for (std::size_t i = 0; i < theta.size(); ++i) {
    worst = std::max({worst, std::abs(px[i] - m * l * std::cos(theta[i]) * omega[i]),
                      std::abs(py[i] - m * l * std::sin(theta[i]) * omega[i])});
  }
  EXPECT_LE(worst, 10 * 1e-10);  // 10 atol
  EXPECT_GT(run.time.back(), 100 * period - 0.02);
  std::printf("pendulum: constraint residual %.3g over %zu rows\n", worst, theta.size());
}

}  // namespace
}  // namespace bondsim::models::test
