// a state's own tolerances (rtol, atol on C, I and integrators) against closed forms, and their
// errors
#include <gtest/gtest.h>

#include <bondsim/bondgraph/model_error.h>
#include <bondsim/bondgraph/model_io.h>
#include <bondsim/dae/compiled_model.h>

#include <cmath>
#include <string>

#include "compiler_run_helpers.h"

namespace bondsim::dae::test {
namespace {

// two integrators of cos(w t), the second with its own tolerance `own` (empty: none)
std::string twoIntegrators(const std::string& own) {
  return R"xml(<?xml version="1.0" encoding="UTF-8"?>
<bondgraph version="1" name="two_integrators">
  <parameter name="w" value="10"/>
  <document>
    <component name="Rate" kind="input" x="0" y="0"><property name="y" value="cos(w*t)"/></component>
    <component name="Loose" kind="integrator" x="100" y="0"/>
    <component name="Tight" kind="integrator" x="100" y="100">)xml" +
         own + R"xml(</component>
    <component name="Node" kind="node" x="50" y="0">
      <port name="u" kind="in" side="left" offset="0.5"/>
      <port name="y1" kind="out" side="right" offset="0.5"/>
      <port name="y2" kind="out" side="bottom" offset="0.5"/>
    </component>
    <component name="Plot" kind="xt-plot" x="200" y="0">
      <port name="a" kind="in" side="left" offset="0.3"/>
      <port name="b" kind="in" side="left" offset="0.6"/>
    </component>
    <signal from="Loose.y" to="Plot.a"/>
    <signal from="Tight.y" to="Plot.b"/>
    <signal from="Rate.y" to="Node.u"/>
    <signal from="Node.y1" to="Loose.u"/>
    <signal from="Node.y2" to="Tight.u"/>
  </document>
  <output name="loose" expression="Loose.y"/>
  <output name="tight" expression="Tight.y"/>
</bondgraph>
)xml";
}

std::string compileError(const std::string& xml) {
  try {
    compileModel(bondgraph::readModelString(xml, "tolerances.bgm"));
  } catch (const bondgraph::ModelError& e) {
    return e.what();
  }
  return "no error";
}

// the worst error of output `k` against sin(w t) / w, run at rtol = atol = 1e-5
double worstError(const std::string& own, std::size_t k) {
  SolverOptions options = tightOptions(3.0, 0.01);
  options.relativeTolerance = 1e-5;
  options.absoluteTolerance = 1e-5;
  options.maxStep = 0.0;
  const Trace trace =
      runModel(bondgraph::readModelString(twoIntegrators(own), "tolerances.bgm"), options);
  double worst = 0.0;
  for (std::size_t i = 0; i < trace.time.size(); ++i) {
    const double exact = std::sin(10.0 * trace.time[i]) / 10.0;  // the closed form
    worst = std::max(worst, std::abs(trace.outputs[i][k] - exact));
  }
  return worst;
}

TEST(StateTolerances, AStatesOwnToleranceTightensIt) {
  const double run = worstError("", 1);
  const double own = worstError(
      R"(<property name="rtol" value="1e-11"/><property name="atol" value="1e-11"/>)", 1);
  std::printf("the run's tolerance 1e-5: worst error %.3g; its own 1e-11: %.3g\n", run, own);
  EXPECT_LE(own, 1e-8);
  EXPECT_GE(run, 100 * own);
  EXPECT_LE(run, 1e-3);
}

TEST(StateTolerances, WithoutOwnToleranceBothFollowTheRun) {
  const Trace trace = runModel(bondgraph::readModelString(twoIntegrators(""), "tolerances.bgm"),
                               tightOptions(1.0, 0.01));
  for (std::size_t k = 0; k < trace.time.size(); ++k)
    EXPECT_DOUBLE_EQ(trace.outputs[k][0], trace.outputs[k][1]) << trace.time[k];
}

TEST(StateTolerances, AToleranceMustBeAPositiveConstant) {
  EXPECT_NE(compileError(twoIntegrators(R"(<property name="rtol" value="0"/>)"))
                .find("property 'rtol' is 0: a tolerance must be positive and finite"),
            std::string::npos);
  EXPECT_NE(compileError(twoIntegrators(R"(<property name="atol" value="-1e-9"/>)"))
                .find("property 'atol' is -1e-09: a tolerance must be positive and finite"),
            std::string::npos);
  EXPECT_NE(compileError(twoIntegrators(R"(<property name="rtol" value="1e-9*t"/>)"))
                .find("property 'rtol' must be constant"),
            std::string::npos);
  // the message names the element
  EXPECT_NE(compileError(twoIntegrators(R"(<property name="rtol" value="0"/>)")).find("Tight"),
            std::string::npos);
}

}  // namespace
}  // namespace bondsim::dae::test
