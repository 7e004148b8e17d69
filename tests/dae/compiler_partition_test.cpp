// output partition: what only feeds outputs leaves the simultaneous solve, and a transformer
// with a free effort side (c * e = 0) is solved as e = 0
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "compiler_run_helpers.h"
#include "compiler_test_models.h"

namespace bondsim::dae::test {
namespace {

using bondgraph::ElementKind;
using bondgraph::PortKind;
using bondgraph::PowerDirection;

constexpr double kPi = std::numbers::pi;

CompileOptions withoutPartition() {
  CompileOptions o;
  o.partitionOutputs = false;
  return o;
}

// a free roller: SE e = 0 behind a TF whose arm 2 + cos(theta) follows a turning angle, the
// other side driven by a flow source through a 0-junction; the roller's spin is integrated
bondgraph::Model freeRoller(double omega) {
  bondgraph::Model m;
  m.name = "free-roller";
  auto& d = m.root;
  d.parameters = {parameter("omega", std::to_string(omega), "rad/s")};
  d.components.push_back(element("Speed", ElementKind::Input, {{"y", "omega"}}));
  d.components.push_back(element("Angle", ElementKind::Integrator));
  d.components.push_back(element("Free", ElementKind::SE, {{"e", "0"}}));
  d.components.push_back(
      withPorts("Roll", ElementKind::OneJunction,
                {powerPort("a", PowerDirection::In), powerPort("o", PowerDirection::Out),
                 signalPort("w", PortKind::SignalOut)}));
  d.components.push_back(withPorts("Arm", ElementKind::TF, {signalPort("c", PortKind::SignalIn)},
                                   {{"m", "2 + cos(c)"}}));
  d.components.push_back(
      withPorts("Contact", ElementKind::ZeroJunction,
                {powerPort("a", PowerDirection::In), powerPort("b", PowerDirection::In)}));
  d.components.push_back(element("Slide", ElementKind::SF, {{"f", "0.5*cos(t)"}}));
  d.components.push_back(element("Spin", ElementKind::Integrator));
  bond(d, at("Free", "p"), at("Roll", "a"));
  bond(d, at("Roll", "o"), at("Arm", "1"));
  bond(d, at("Arm", "2"), at("Contact", "a"));
  bond(d, at("Slide", "p"), at("Contact", "b"));
  signal(d, at("Speed", "y"), at("Angle", "u"));
  signal(d, at("Angle", "y"), at("Arm", "c"));
  d.components.push_back(
      withPorts("Plot", ElementKind::XTPlot, {signalPort("turned", PortKind::SignalIn)}));
  signal(d, at("Roll", "w"), at("Spin", "u"));
  signal(d, at("Spin", "y"), at("Plot", "turned"));
  m.outputs = {{"spin", "Roll.w", 0, ""}, {"turned", "Spin.y", 0, ""}};
  return m;
}

TEST(CompilerPartition, FreeTransformerSideIsSolvedAsZeroEffortAndItsFlowIsExplicit) {
  const CompiledModel model = compileModel(freeRoller(3.0));
  const ModelInfo info = model.info();
  // IDA keeps only the roller's turned angle (the arm's angle, an integral of time alone, is
  // integrated apart); the roller's flow is an explicit output
  EXPECT_EQ(info.sizeReport, "1 differential + 0 algebraic equations");
  EXPECT_EQ(info.timeSignals, 1u);
  EXPECT_GE(info.explicitEquations, 1u);
  EXPECT_EQ(info.uncontrolledStates, 0u);
  EXPECT_EQ(jacobianMismatches(model, 0.2), "");
  const Trace trace = runModel(freeRoller(3.0), tightOptions(2.0, 0.1));
  for (std::size_t i = 0; i < trace.time.size(); ++i) {
    const double t = trace.time[i];
    // the 0-junction sums the two inflows to zero: the TF's port 2 takes -0.5 cos t
    const double spin = -0.5 * std::cos(t) / (2.0 + std::cos(3.0 * t));
    EXPECT_NEAR(trace.outputs[i][0], spin, 1e-7) << "t = " << t;
  }
}

TEST(CompilerPartition, ErrorControlledIntegralOfASawtoothKeepsItsEvents) {
  // the area integrates a jumping rate and, under error control, still needs the sector
  // events to stay accurate
  const CompiledModel model = compileModel(rotatingSawtooth(2.0));
  EXPECT_EQ(model.info().eventFunctions, 2u);
  EXPECT_EQ(model.info().uncontrolledStates, 0u);
  const Trace trace = runModel(rotatingSawtooth(2.0), tightOptions(5.0, 0.05));
  EXPECT_EQ(trace.result.events, 10);
  for (std::size_t i = 0; i < trace.time.size(); ++i) {
    const double u = 2.0 * trace.time[i] + kPi / 6;
    EXPECT_NEAR(trace.outputs[i][0], std::fmod(u, kPi / 3), 1e-9) << "t = " << trace.time[i];
  }
}

TEST(CompilerPartition, IntegralWithErrorControlOffNeedsNoEvents) {
  bondgraph::Model m = rotatingSawtooth(2.0);
  for (auto& c : m.root.components) {
    if (c.name == "Area") c.properties.push_back({"error-control", "off"});
  }
  const CompiledModel model = compileModel(m);
  EXPECT_EQ(model.info().eventFunctions, 0u);
  EXPECT_EQ(model.info().uncontrolledStates, 1u);
  SolverOptions options = tightOptions(5.0, 0.05);
  options.maxStep = 0.001;
  const Trace trace = runModel(m, options);
  EXPECT_EQ(trace.result.events, 0);
  EXPECT_EQ(trace.result.run.statistics.errorTestFailures, 0);
  for (std::size_t i = 0; i < trace.time.size(); ++i) {
    const double u = 2.0 * trace.time[i] + kPi / 6;
    EXPECT_NEAR(trace.outputs[i][0], std::fmod(u, kPi / 3), 1e-9) << "t = " << trace.time[i];
  }
  // without error control the area is as good as the steps: here 1 ms steps, 10 jumps
  const double u = 2.0 * 5.0 + kPi / 6;
  const double n = std::floor(u / (kPi / 3)), r = u - n * kPi / 3;
  const double area = (n * kPi * kPi / 18 + r * r / 2 - kPi * kPi / 72) / 2.0;
  EXPECT_NEAR(trace.outputs.back()[1], area, 1e-3);
}

TEST(CompilerPartition, ErrorControlMustBeOnOrOff) {
  bondgraph::Model m = rotatingSawtooth(2.0);
  for (auto& c : m.root.components) {
    if (c.name == "Area") c.properties.push_back({"error-control", "maybe"});
  }
  try {
    compileModel(m);
    FAIL() << "compiled";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("property 'error-control' is 'maybe': write on or off"),
              std::string::npos)
        << e.what();
  }
}

TEST(CompilerPartition, PartitionOnAndOffGiveTheSameResults) {
  for (const auto& model :
       {seriesRlc(2.0, 0.5, 0.2, 0.05), massSpringDamper(1.0, 4.0, 0.3, 0.1),
        dcMotorGearLoad(12, 2, 0.5, 0.01, 0.002, 0.25, 0.4, 0.05), vectorRc(""), freeRoller(3.0)}) {
    const Trace on = runModel(model, tightOptions(1.0, 0.1));
    const Trace off = runModel(model, tightOptions(1.0, 0.1), withoutPartition());
    EXPECT_LE(compileModel(model).size(), compileModel(model, withoutPartition()).size())
        << model.name;
    expectSameOutputs(on, off, model.name);
  }
}

}  // namespace
}  // namespace bondsim::dae::test
