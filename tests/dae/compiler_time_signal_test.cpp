// integrators whose input reads time alone leave IDA and are integrated apart: closed forms,
// a jump in the input (still an event for what reads the integral), elimination on and off
#include <gtest/gtest.h>

#include <bondsim/bondgraph/model_io.h>
#include <bondsim/dae/compiled_model.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "compiler_run_helpers.h"

namespace bondsim::dae::test {
namespace {

// Ramp integrates `input` (a function of t); Lag follows it, y' = (x - y) / tau
std::string rampAndLag(const std::string& input) {
  return R"xml(<?xml version="1.0" encoding="UTF-8"?>
<bondgraph version="1" name="ramp_and_lag">
  <parameter name="tau" value="0.5"/>
  <document>
    <component name="Input" kind="input" x="0" y="0"><property name="y" value=")xml" +
         input + R"xml("/></component>
    <component name="Ramp" kind="integrator" x="100" y="0"><property name="y0" value="0.25"/></component>
    <component name="Error" kind="function" x="200" y="0">
      <port name="x" kind="in" side="left" offset="0.3"/>
      <port name="y" kind="in" side="left" offset="0.6"/>
      <port name="r" kind="out" side="right" offset="0.5"/>
      <property name="r" value="(x - y)/tau"/>
    </component>
    <component name="Lag" kind="integrator" x="300" y="0"/>
    <signal from="Input.y" to="Ramp.u"/>
    <signal from="Ramp.y" to="Error.x"/>
    <signal from="Error.r" to="Lag.u"/>
    <signal from="Lag.y" to="Error.y"/>
  </document>
  <output name="x" expression="Ramp.y"/>
  <output name="y" expression="Lag.y"/>
</bondgraph>
)xml";
}

constexpr double kTau = 0.5, kX0 = 0.25;

// y' = (x - y) / tau, y(t0) = y0, for x = a + b (t - t0): y = x - b tau + (y0 - a + b tau) e^(..)
double lag(double a, double b, double y0, double s) {
  return a + b * s - b * kTau + (y0 - a + b * kTau) * std::exp(-s / kTau);
}

// the input 2 (t >= 1): x = x0 + 2 max(0, t - 1)
double rampAfterStep(double t) {
  return kX0 + 2.0 * std::max(0.0, t - 1.0);
}
double lagAfterStep(double t) {
  const double at1 = lag(kX0, 0.0, 0.0, 1.0);
  return t < 1.0 ? lag(kX0, 0.0, 0.0, t) : lag(kX0, 2.0, at1, t - 1.0);
}

TEST(CompilerTimeSignals, AStepInputIsIntegratedApartAndStaysAnEvent) {
  const auto model = bondgraph::readModelString(rampAndLag("t >= 1 ? 2 : 0"), "ramp.bgm");
  const ModelInfo info = compileModel(model).info();
  EXPECT_EQ(info.timeSignals, 1u);
  EXPECT_EQ(info.differentialEquations, 1u);  // the lag alone
  EXPECT_GE(info.eventFunctions, 1u);         // t = 1: the lag's input has a kink there
  const Trace trace = runModel(model, tightOptions(3.0, 0.01));
  ASSERT_EQ(trace.time.size(), 301u);
  double worstX = 0.0, worstY = 0.0;
  for (std::size_t i = 0; i < trace.time.size(); ++i) {
    worstX = std::max(worstX, std::abs(trace.outputs[i][0] - rampAfterStep(trace.time[i])));
    worstY = std::max(worstY, std::abs(trace.outputs[i][1] - lagAfterStep(trace.time[i])));
  }
  EXPECT_LT(worstX, 1e-12);  // apart from IDA: to rounding
  EXPECT_LT(worstY, 1e-6);   // IDA at rtol 1e-8 on a signal of range 4
  std::printf("time signal: x %.3g, y %.3g\n", worstX, worstY);
}

TEST(CompilerTimeSignals, WithoutEliminationIDAIntegratesItAndAgrees) {
  const auto model = bondgraph::readModelString(rampAndLag("t >= 1 ? 2 : 0"), "ramp.bgm");
  CompileOptions keep;
  keep.eliminateTrivialEquations = false;
  EXPECT_EQ(compileModel(model, keep).info().timeSignals, 0u);  // its input is an unknown
  const Trace trace = runModel(model, tightOptions(3.0, 0.01), keep);
  for (std::size_t i = 0; i < trace.time.size(); ++i) {
    EXPECT_NEAR(trace.outputs[i][0], rampAfterStep(trace.time[i]), 1e-6) << trace.time[i];
    EXPECT_NEAR(trace.outputs[i][1], lagAfterStep(trace.time[i]), 1e-6) << trace.time[i];
  }
}

TEST(CompilerTimeSignals, AStepOnAtTheStartCounts) {
  // t >= 0 and t > 0 are 1 for every t > 0: the ramp rises from the start
  for (const std::string input : {"t >= 0 ? 1 : 0", "t > 0 ? 1 : 0"}) {
    const auto model = bondgraph::readModelString(rampAndLag(input), "ramp.bgm");
    const Trace trace = runModel(model, tightOptions(1.0, 0.1));
    for (std::size_t i = 0; i < trace.time.size(); ++i) {
      EXPECT_NEAR(trace.outputs[i][0], kX0 + trace.time[i], 1e-12) << input;
      EXPECT_NEAR(trace.outputs[i][1], lag(kX0, 1.0, 0.0, trace.time[i]), 1e-6) << input;
    }
  }
}

TEST(CompilerTimeSignals, ASmoothInputIsExactOverALongRun) {
  // x' = cos(t) over 200 s: sin accumulates no drift (IDA's error would grow with the steps)
  const auto model = bondgraph::readModelString(rampAndLag("cos(t)"), "ramp.bgm");
  SolverOptions options = tightOptions(200.0, 0.5);
  options.relativeTolerance = 1e-6;
  options.absoluteTolerance = 1e-6;
  const Trace trace = runModel(model, options);
  double worst = 0.0;
  for (std::size_t i = 0; i < trace.time.size(); ++i) {
    worst = std::max(worst, std::abs(trace.outputs[i][0] - (kX0 + std::sin(trace.time[i]))));
  }
  EXPECT_LT(worst, 1e-12);
}

}  // namespace
}  // namespace bondsim::dae::test
