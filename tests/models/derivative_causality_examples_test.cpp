// the models of models/examples/derivative_causality (index 2, reduced by the compiler) against
// closed forms and minimal-coordinate references integrated here by classical Runge-Kutta, at the
// files' own tolerances (rtol 1e-8) and without suppress-alg, with elimination on and off; the
// pendulum's constraint over 100 periods
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "example_run.h"

namespace bondsim::models::test {
namespace {

// the file's own settings: no suppress-alg
ExampleRun runCausality(const std::string& file, bool eliminate, double endTime = 0.0) {
  ExampleRun run = runExample("derivative_causality/" + file, eliminate, endTime);
  EXPECT_FALSE(run.suppressAlgebraic) << file;
  return run;
}

// (theta, omega) of theta'' = accel(theta, omega) from (theta0, 0), at the run's rows
std::vector<std::array<double, 2>> minimalCoordinates(
    double theta0, const std::function<double(double, double)>& accel, const ExampleRun& run) {
  return rk4<2>(
      [&](double, const std::array<double, 2>& y) {
        return std::array<double, 2>{y[1], accel(y[0], y[1])};
      },
      {theta0, 0.0}, 1e-4, run.time);
}

class DerivativeCausality : public ::testing::TestWithParam<bool> {};

TEST_P(DerivativeCausality, RigidGearFollowsTheCombinedInertia) {
  const ExampleRun run = runCausality("rigid_gear.bgm", GetParam());
  EXPECT_EQ(run.info.structuralIndex, 2u);
  EXPECT_EQ(run.info.dummyDerivatives, (std::vector<std::string>{"Motor.p"}));
  // (m1 + n^2 m2) v1' = F - n^2 b v1 from rest
  const double F = 2, m1 = 1, m2 = 0.5, n = 3, b = 0.4;
  const double vEnd = F / (n * n * b), tau = (m1 + n * n * m2) / (n * n * b);
  const auto v1 = [&](std::size_t i) { return vEnd * (1 - std::exp(-run.time[i] / tau)); };
  expectFollowsRows(run, "p1", [&](std::size_t i) { return m1 * v1(i); });
  expectFollowsRows(run, "p2", [&](std::size_t i) { return m2 * n * v1(i); });
  expectFollowsRows(run, "v2", [&](std::size_t i) { return n * v1(i); });
}

TEST_P(DerivativeCausality, PendulumOfTwoMassesFollowsItsAngle) {
  const ExampleRun run = runCausality("pendulum.bgm", GetParam());
  EXPECT_EQ(run.info.structuralIndex, 2u);
  // the bob's two masses leave the states, the angle and the hub stay
  EXPECT_EQ(run.info.dummyDerivatives, (std::vector<std::string>{"MassX.p", "MassY.p"}));
  const double m = 0.8, l = 0.6, J = 0.05, g = 9.81;
  const auto exact = minimalCoordinates(
      1.2, [&](double th, double) { return -m * g * l * std::sin(th) / (J + m * l * l); }, run);
  expectFollowsRows(run, "theta", [&](std::size_t i) { return exact[i][0]; });
  expectFollowsRows(run, "omega", [&](std::size_t i) { return exact[i][1]; });
  expectFollowsRows(run, "px",
                    [&](std::size_t i) { return m * l * std::cos(exact[i][0]) * exact[i][1]; });
  expectFollowsRows(run, "py",
                    [&](std::size_t i) { return m * l * std::sin(exact[i][0]) * exact[i][1]; });
}

TEST_P(DerivativeCausality, SliderCrankFollowsItsCrankAngle) {
  const ExampleRun run = runCausality("slider_crank.bgm", GetParam());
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
      run);
  expectFollowsRows(run, "theta", [&](std::size_t i) { return exact[i][0]; });
  expectFollowsRows(run, "omega", [&](std::size_t i) { return exact[i][1]; });
  expectFollowsRows(run, "p", [&](std::size_t i) { return m * k(exact[i][0]) * exact[i][1]; });
}

INSTANTIATE_TEST_SUITE_P(Elimination, DerivativeCausality, ::testing::Values(false, true),
                         [](const auto& info) {
                           return info.param ? "eliminated" : "not_eliminated";
                         });

TEST(DerivativeCausality, PendulumKeepsItsConstraintOver100Periods) {
  // the hidden constraint stays in the reduced DAE: no drift, px = m l cos(theta) omega
  const double m = 0.8, l = 0.6, J = 0.05, g = 9.81;
  const double period = 2 * std::acos(-1.0) * std::sqrt((J + m * l * l) / (m * g * l));  // small
  const ExampleRun run = runCausality("pendulum.bgm", true, 100 * period);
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
