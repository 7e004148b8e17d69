// the Robotino Reference (paper section 3.4) compiled from models/robotino and run as in section 4
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "robotino_run.h"

namespace bondsim::models::test {
namespace {

constexpr double kPi = std::numbers::pi;

std::filesystem::path referenceModel() {
  return std::filesystem::path(BONDSIM_SOURCE_DIR) / "models/robotino/robotino_reference.bgm";
}

std::size_t column(const dae::CompiledModel& model, const std::string& name) {
  const auto& names = model.outputNames();
  const auto it = std::find(names.begin(), names.end(), name);
  EXPECT_NE(it, names.end()) << name;
  return static_cast<std::size_t>(it - names.begin());
}

// the rose of eqs. (24)-(26) with ampl = 2 m, k = 3, a = 0.1 rad/s, phi = a t + 5 pi/6
struct Rose {
  double x, y, vx, vy;
};
Rose rose(double t) {
  const double ampl = 2.0, k = 3.0, a = 0.1, phi = a * t + 5 * kPi / 6;
  return {ampl * std::cos(k * phi) * std::cos(phi), ampl * std::cos(k * phi) * std::sin(phi),
          ampl * a * (-k * std::sin(k * phi) * std::cos(phi) - std::cos(k * phi) * std::sin(phi)),
          ampl * a * (-k * std::sin(k * phi) * std::sin(phi) + std::cos(k * phi) * std::cos(phi))};
}

TEST(RobotinoReference, FollowsTheRoseAndItsTangent) {
  const LoadedModel loaded = loadModel(referenceModel());
  const dae::CompiledModel model = compileLoaded(loaded);
  const RunTrace trace = runTrace(model, paperRunOptions());
  ASSERT_EQ(trace.time.size(), 2501u);
  EXPECT_DOUBLE_EQ(trace.time.back(), 50.0);
  const std::size_t x = column(model, "Xref"), y = column(model, "Yref"),
                    phi = column(model, "phiref"), omega = column(model, "omegaref");
  // the heading starts tangent to the path (fourth quadrant: -30 degrees)
  EXPECT_NEAR(trace.outputs[0][phi], -kPi / 6, 1e-12);
  double unwrapped = -kPi / 6, worstHeading = 0.0, worstPath = 0.0;
  for (std::size_t i = 0; i < trace.time.size(); ++i) {
    const Rose r = rose(trace.time[i]);
    worstPath = std::max(
        {worstPath, std::abs(trace.outputs[i][x] - r.x), std::abs(trace.outputs[i][y] - r.y)});
    // the integrated heading rate (eqs. 28-29) stays on the tangent atan2(vY, vX), unwrapped
    const double tangent = std::atan2(r.vy, r.vx);
    unwrapped += std::remainder(tangent - unwrapped, 2 * kPi);
    worstHeading = std::max(worstHeading, std::abs(trace.outputs[i][phi] - unwrapped));
    EXPECT_GT(trace.outputs[i][omega], 0.0);
  }
  EXPECT_LT(worstPath, 1e-12);
  EXPECT_LT(worstHeading, 1e-7);
  std::printf("reference: worst heading error %.3g rad, worst path error %.3g m\n", worstHeading,
              worstPath);
  // three petals of pi each take 31.4 s: at 50 s the heading has turned a good deal more than 2 pi
  EXPECT_GT(trace.outputs.back()[phi] - trace.outputs.front()[phi], 2 * kPi);
}

TEST(RobotinoReference, InfoReportsItsEquations) {
  const LoadedModel loaded = loadModel(referenceModel());
  const dae::ModelInfo reduced = compileLoaded(loaded).info();
  const dae::ModelInfo flat = compileLoaded(loaded, false).info();
  // one state, the heading; everything else is explicit in t and eliminated
  EXPECT_EQ(reduced.differentialEquations, 1u);
  EXPECT_EQ(reduced.eventFunctions, 0u);
  EXPECT_EQ(reduced.sizeReport, "1 differential + " + std::to_string(reduced.algebraicEquations) +
                                    " algebraic equations");
  EXPECT_GT(flat.differentialEquations + flat.algebraicEquations,
            reduced.differentialEquations + reduced.algebraicEquations);
  EXPECT_EQ(reduced.outputs, (std::vector<std::string>{"Xref", "Yref", "phiref", "omegaref"}));
  std::printf("reference: flat %s, reduced %s\n", flat.sizeReport.c_str(),
              reduced.sizeReport.c_str());
}

// the full model, models/robotino/robotino.bgm
std::filesystem::path fullModel() {
  return std::filesystem::path(BONDSIM_SOURCE_DIR) / "models/robotino/robotino.bgm";
}

TEST(RobotinoModel, FollowsTheRoseAtThePapersLevel) {
  const LoadedModel loaded = loadModel(fullModel());
  const dae::CompiledModel model = compileLoaded(loaded);
  // index 2 (rigidly tied inertias), reduced to 1 by the compiler; the derivative filters of the
  // speed loops amplify the states' errors 1/Tf-fold into their rates, so the algebraic unknowns
  // stay out of the error test (suppress-alg, as the model file says)
  dae::SolverOptions options = paperRunOptions();
  options.suppressAlgebraicErrorTest = true;
  const RunTrace trace = runTrace(model, options);
  ASSERT_EQ(trace.time.size(), 2501u);
  const std::size_t xc = column(model, "Xc"), yc = column(model, "Yc"), phi = column(model, "phi"),
                    xr = column(model, "Xref"), yr = column(model, "Yref"),
                    pr = column(model, "phiref");
  double dx = 0.0, dy = 0.0, dphi = 0.0, dtangent = 0.0;
  double tangent = -kPi / 6;  // the rose's exact tangent angle, unwrapped (independent of phiref)
  for (std::size_t i = 0; i < trace.time.size(); ++i) {
    const Rose r = rose(trace.time[i]);
    tangent += std::remainder(std::atan2(r.vy, r.vx) - tangent, 2 * kPi);
    if (trace.time[i] < 1.0) continue;
    const auto& o = trace.outputs[i];
    dx = std::max(dx, std::abs(o[xc] - o[xr]));
    dy = std::max(dy, std::abs(o[yc] - o[yr]));
    dphi = std::max(dphi, std::abs(o[phi] - o[pr]));
    dtangent = std::max(dtangent, std::abs(o[phi] - tangent));
  }
  std::printf("robotino: max |Xc - Xref| %.3g m, |Yc - Yref| %.3g m, |phi - phiref| %.3g rad\n", dx,
              dy, dphi);
  std::printf("robotino: max |phi - exact tangent angle| %.3g rad\n", dtangent);
  // measured 8.33e-7 rad: phiref is integrated apart from IDA (a function of time alone) and the
  // chassis heading carries its own tolerances (rtol = atol = 1e-10 in a run at 1e-6); with the
  // run's, 1.52e-6
  EXPECT_LE(dtangent, 1e-6);
  EXPECT_LE(dx, 2e-5);
  EXPECT_LE(dy, 2e-5);
  EXPECT_LE(dphi, 1e-5);
  // the aim, reached with the paper's roller switch once its output-only part left the solve
  // (measured 1.36e-6 m, 1.91e-6 m, 8.33e-7 rad)
  EXPECT_LE(dx, 2.5e-6);
  EXPECT_LE(dy, 2.5e-6);
  EXPECT_LE(dphi, 1e-6);
  // the roller switches (eqs. 10-11) cost no crowd of failed steps (measured: 47 and 93, of
  // 3064 steps; the tight heading tolerance costs most of them: 2 and 58 of 2804 without)
  const auto& stats = trace.result.run.statistics;
  std::printf("robotino: %ld steps, %ld error-test failures, %ld convergence failures\n",
              stats.steps, stats.errorTestFailures, stats.nonlinearConvergenceFailures);
  EXPECT_LE(stats.errorTestFailures, 60);
  EXPECT_LE(stats.nonlinearConvergenceFailures, 400);
  for (const char* name : {"omega1", "omega2", "omega3", "theta1", "theta2", "theta3"})
    EXPECT_TRUE(std::isfinite(trace.outputs.back()[column(model, name)])) << name;
}

TEST(RobotinoModel, InfoReportsItsEquations) {
  const LoadedModel loaded = loadModel(fullModel());
  // the paper has 28 + 206 (models/robotino/README.md explains the difference)
  const dae::ModelInfo info = compileLoaded(loaded).info();
  // the reference heading, an integral of time alone, is integrated apart from IDA; the three
  // rotors and the six wheel momenta are in derivative causality (index 2, reduced): 27 - 9
  EXPECT_EQ(info.sizeReport, "18 differential + 102 algebraic equations");
  // 583 before the tracking error |e| (four signal nodes and its function: 9 more)
  EXPECT_EQ(info.flatSizeReport, "46 differential + 592 algebraic equations");
  EXPECT_EQ(info.timeSignals, 1u);
  // each planar rotation's four modulated transformers couple its two axes: two loops apiece
  ASSERT_EQ(info.algebraicLoops.size(), 6u);
  for (std::size_t k = 0; k < 6; ++k) {
    const std::string prefix = "Chassis.Dynamics.Transform" + std::to_string(k / 2 + 1) + ".";
    EXPECT_EQ(info.algebraicLoops[k].unknowns.size(), 10u);
    for (const auto& c : info.algebraicLoops[k].components) EXPECT_EQ(c.rfind(prefix, 0), 0u) << c;
  }
  EXPECT_EQ(info.structuralIndex, 2u);
  EXPECT_EQ(info.differentiatedEquations.size(), 24u);
  EXPECT_EQ(info.dummyDerivatives,
            (std::vector<std::string>{
                "Chassis.Driver1.Jm_.p", "Chassis.Driver2.Jm_.p", "Chassis.Driver3.Jm_.p",
                "Wheel1.RotDynamics.LX.p", "Wheel1.RotDynamics.LY.p", "Wheel2.RotDynamics.LX.p",
                "Wheel2.RotDynamics.LY.p", "Wheel3.RotDynamics.LX.p", "Wheel3.RotDynamics.LY.p"}));
  EXPECT_EQ(compileLoaded(loaded, false).info().structuralIndex, 2u);
  // the roller switch of eqs. (10)-(11) only feeds the roller spins: evaluated, not an event;
  // the 18 roller angles are quadratures, integrated apart from IDA's 18 states; the wheel
  // momenta in derivative causality become explicit outputs of their constraint
  EXPECT_EQ(info.eventFunctions, 0u);
  EXPECT_EQ(info.explicitEquations, 46u);  // with |e|, an output IDA never sees
  EXPECT_EQ(info.quadratures, 18u);
  EXPECT_EQ(info.uncontrolledStates, 18u);
  EXPECT_EQ(info.states.size(), 46u);
}

}  // namespace
}  // namespace bondsim::models::test
