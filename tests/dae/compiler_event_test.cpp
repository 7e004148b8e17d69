// discontinuities as events: mod sectors, floor, comparisons and abs held between roots
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "compiler_run_helpers.h"
#include "compiler_test_models.h"

namespace bondsim::dae::test {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kSector = kPi / 3;

// these models feed their discontinuities to outputs only, which the output partition would
// evaluate directly; the events are what is tested here
CompileOptions withEvents() {
  CompileOptions o;
  o.partitionOutputs = false;
  return o;
}

// integral of mod(u, P) from 0 to u for u >= 0 (whole teeth plus the partial one)
double sawArea(double u) {
  const double n = std::floor(u / kSector);
  const double r = u - n * kSector;
  return n * kSector * kSector / 2 + r * r / 2;
}

TEST(CompilerEvents, RotatingAngleThroughModSwitchesSectorsAtTheRoots) {
  const double omega = 2.0, end = 5.0;
  const Trace trace = runModel(rotatingSawtooth(omega), tightOptions(end, 0.05), withEvents());
  // sector boundaries of theta + pi/6 crossed: floor((omega T + pi/6) / (pi/3)) = 10
  EXPECT_EQ(trace.result.events, 10);
  EXPECT_EQ(trace.result.run.statistics.rootEvents, 10);
  for (std::size_t i = 0; i < trace.time.size(); ++i) {
    const double t = trace.time[i];
    const double u = omega * t + kPi / 6;
    EXPECT_NEAR(trace.outputs[i][0], std::fmod(u, kSector), 1e-7) << "s at t = " << t;
    const double area = (sawArea(u) - sawArea(kPi / 6)) / omega;
    EXPECT_NEAR(trace.outputs[i][1], area, 10 * 1e-8 * std::max(1.0, area)) << "area at t = " << t;
  }
  // the switches cost no crowd of failed steps
  EXPECT_LE(trace.result.run.statistics.errorTestFailures, 10);
}

TEST(CompilerEvents, NegativeRotationFollowsCFmodAroundZero) {
  const double omega = -2.0, end = 5.0;
  const Trace trace = runModel(rotatingSawtooth(omega), tightOptions(end, 0.05), withEvents());
  // u runs from pi/6 down to pi/6 - 10; fmod jumps at -pi/3, ..., -9 pi/3 but not at 0
  EXPECT_EQ(trace.result.events, 9);
  for (std::size_t i = 0; i < trace.time.size(); ++i) {
    const double u = omega * trace.time[i] + kPi / 6;
    EXPECT_NEAR(trace.outputs[i][0], std::fmod(u, kSector), 1e-7) << "t = " << trace.time[i];
  }
}

bondgraph::Model switchedInput() {
  bondgraph::Model m;
  m.name = "switched";
  auto& d = m.root;
  d.components.push_back(element("Drive", bondgraph::ElementKind::Input,
                                 {{"y", "(t < 1.2 ? 2 : 0) + floor(2*t) + abs(t - 0.7)"}}));
  d.components.push_back(element("Sum", bondgraph::ElementKind::Integrator));
  d.components.push_back(withPorts("Plot", bondgraph::ElementKind::XTPlot,
                                   {signalPort("x", bondgraph::PortKind::SignalIn)}));
  signal(d, at("Drive", "y"), at("Sum", "u"));
  signal(d, at("Sum", "y"), at("Plot", "x"));
  m.outputs = {{"drive", "Drive.y", 0, ""}, {"sum", "Sum.y", 0, ""}};
  return m;
}

TEST(CompilerEvents, FloorComparisonAndAbsAreHeldBetweenRoots) {
  const Trace trace = runModel(switchedInput(), tightOptions(2.3, 0.1), withEvents());
  // roots: t = 1.2 (comparison), 0.5, 1, 1.5, 2 (floor), 0.7 (abs)
  EXPECT_EQ(trace.result.events, 6);
  const double t = trace.time.back();
  ASSERT_DOUBLE_EQ(t, 2.3);
  EXPECT_NEAR(trace.outputs.back()[0], 0 + 4 + 1.6, 1e-9);
  // 2 * 1.2 + (0.5 (0 + 1 + 2 + 3) + 0.3 * 4) + (0.7^2 + 1.6^2) / 2
  EXPECT_NEAR(trace.outputs.back()[1], 2.4 + 4.2 + 1.525, 1e-7);
}

TEST(CompilerEvents, EventModelJacobianMatchesFiniteDifferences) {
  EXPECT_EQ(jacobianMismatches(compileModel(switchedInput(), withEvents()), 0.2), "");
  EXPECT_EQ(compileModel(switchedInput(), withEvents()).info().eventFunctions,
            5u);  // comparison 2 (g - h, g + h), floor 2, abs 1
}

}  // namespace
}  // namespace bondsim::dae::test

namespace bondsim::dae::test {
namespace {

TEST(CompilerEvents, StartSectorComesFromConsistentValuesWithOrWithoutElimination) {
  // theta0 = 0.8 puts theta + pi/6 in sector 1; the mod argument is a gain's (algebraic) output
  for (bool eliminate : {true, false}) {
    CompileOptions compile = withEvents();
    compile.eliminateTrivialEquations = eliminate;
    const Trace trace = runModel(rotatingSawtooth(2.0, 0.8), tightOptions(5.0, 0.05), compile);
    EXPECT_EQ(trace.result.events, 9) << eliminate;
    for (std::size_t i = 0; i < trace.time.size(); ++i) {
      const double u = 0.8 + 2.0 * trace.time[i] + kPi / 6;
      EXPECT_NEAR(trace.outputs[i][0], std::fmod(u, kSector), 1e-7) << "t = " << trace.time[i];
    }
  }
}

}  // namespace
}  // namespace bondsim::dae::test
