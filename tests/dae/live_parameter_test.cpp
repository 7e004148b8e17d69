// live parameters (CompileOptions::liveParameters): a change mid-run against two runs spliced at
// the change time and against the closed form; the parameters that cannot be live
#include <bondsim/bondgraph/model.h>
#include <bondsim/bondgraph/model_error.h>
#include <bondsim/dae/model_dae.h>
#include <bondsim/expr/printer.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "compiler_run_helpers.h"
#include "compiler_test_models.h"

namespace bondsim::dae::test {
namespace {

using bondgraph::ElementKind;
using bondgraph::Model;
using bondgraph::PowerDirection;

std::string number(double v) {
  return expr::formatNumber(v);
}

// first-order lag: SE U charges C through R; q' = (U - q/C)/R, q(0) = q0; output q
Model rcLag(double U, double R, double C, double q0) {
  Model m;
  m.name = "lag";
  auto& d = m.root;
  d.parameters = {parameter("U", number(U), "V"), parameter("R", number(R), "Ohm"),
                  parameter("Cap", number(C), "F"), parameter("q0", number(q0), "C")};
  d.components.push_back(element("Source", ElementKind::SE, {{"e", "U"}}));
  d.components.push_back(
      withPorts("J", ElementKind::OneJunction,
                {powerPort("in", PowerDirection::In), powerPort("r", PowerDirection::Out),
                 powerPort("c", PowerDirection::Out)}));
  d.components.push_back(element("Res", ElementKind::R, {{"e", "R*f"}}));
  d.components.push_back(element("Cap", ElementKind::C, {{"e", "q/Cap"}, {"q0", "q0"}}));
  bond(d, at("Source", "p"), at("J", "in"));
  bond(d, at("J", "r"), at("Res", "p"));
  bond(d, at("J", "c"), at("Cap", "p"));
  m.outputs = {{"q", "Cap.q", 0, ""}};
  return m;
}

// mass-spring-damper with a start position and momentum; outputs x, p
Model oscillator(double mass, double k, double b, double x0, double p0) {
  Model m;
  m.name = "oscillator";
  auto& d = m.root;
  d.parameters = {parameter("m", number(mass), "kg"), parameter("k", number(k), "N/m"),
                  parameter("b", number(b), "N s/m"), parameter("x0", number(x0), "m"),
                  parameter("p0", number(p0), "kg m/s")};
  d.components.push_back(
      withPorts("J", ElementKind::OneJunction,
                {powerPort("mass", PowerDirection::Out), powerPort("spring", PowerDirection::Out),
                 powerPort("damper", PowerDirection::Out)}));
  d.components.push_back(element("Mass", ElementKind::I, {{"f", "p/m"}, {"p0", "p0"}}));
  d.components.push_back(element("Spring", ElementKind::C, {{"e", "k*q"}, {"q0", "x0"}}));
  d.components.push_back(element("Damper", ElementKind::R, {{"e", "b*f"}}));
  bond(d, at("J", "mass"), at("Mass", "p"));
  bond(d, at("J", "spring"), at("Spring", "p"));
  bond(d, at("J", "damper"), at("Damper", "p"));
  m.outputs = {{"x", "Spring.q", 0, ""}, {"p", "Mass.p", 0, ""}};
  return m;
}

// the runs to splice are compiled like the live one (the same tapes), `name` live but unchanged
CompileOptions withLive(const std::string& name) {
  CompileOptions compile;
  compile.liveParameters = {name};
  return compile;
}

bool atTime(double t, double at) {
  return std::abs(t - at) < 1e-9;
}

// a run with `name` live, set to `value` at the output time tc
Trace liveRun(const Model& model, const SolverOptions& options, const std::string& name, double tc,
              double value) {
  CompileOptions compile;
  compile.liveParameters = {name};
  const CompiledModel compiled = compileModel(model, compile);
  Trace trace;
  trace.result = simulateWithSystem(compiled, options, [&](const OutputRow& row, ModelDae& dae) {
    trace.time.push_back(row.time);
    trace.outputs.push_back(row.outputs);
    if (atTime(row.time, tc)) dae.setLiveParameter(dae.liveParameterIndex(name), value);
    return true;
  });
  return trace;
}

// the live run equals run 1 up to tc and run 2 (started at tc from run 1's end) after it
void expectSpliced(const Trace& live, const Trace& first, const Trace& second, double tc,
                   const std::vector<double>& scale) {
  ASSERT_EQ(live.time.size() + 1, first.time.size() + second.time.size());
  for (std::size_t i = 0; i < live.time.size(); ++i) {
    const bool before = i < first.time.size();
    const Trace& part = before ? first : second;
    const std::size_t j = before ? i : i - first.time.size() + 1;
    ASSERT_NEAR(live.time[i], part.time[j], 1e-12);
    for (std::size_t c = 0; c < scale.size(); ++c) {
      EXPECT_NEAR(live.outputs[i][c], part.outputs[j][c], 1e-7 * scale[c])
          << "output " << c << " at t = " << live.time[i] << (before ? " (run 1)" : " (run 2)");
    }
  }
  EXPECT_TRUE(atTime(first.time.back(), tc));
  EXPECT_TRUE(atTime(second.time.front(), tc));
}

TEST(LiveParameter, LagInputStepMatchesSplicedRunsAndClosedForm) {
  const double U1 = 2.0, U2 = 5.0, R = 0.5, C = 0.4, tc = 0.6, end = 2.0, h = 0.05;
  const double tau = R * C;
  const Trace live = liveRun(rcLag(U1, R, C, 0.0), tightOptions(end, h), "U", tc, U2);
  const Trace first = runModel(rcLag(U1, R, C, 0.0), tightOptions(tc, h), withLive("U"));
  SolverOptions rest = tightOptions(end, h);
  rest.startTime = tc;
  const double qc = first.outputs.back()[0];
  const Trace second = runModel(rcLag(U2, R, C, qc), rest, withLive("U"));
  expectSpliced(live, first, second, tc, {C * U2});
  const double qcExact = C * U1 * (1 - std::exp(-tc / tau));
  for (std::size_t i = 0; i < live.time.size(); ++i) {
    const double t = live.time[i];
    const double exact = t <= tc + 1e-12 ? C * U1 * (1 - std::exp(-t / tau))
                                         : C * U2 + (qcExact - C * U2) * std::exp(-(t - tc) / tau);
    EXPECT_NEAR(live.outputs[i][0], exact, 1e-7 * C * U2) << "q at t = " << t;
  }
  // one restart for the change, counted by the solver
  EXPECT_GE(live.result.run.statistics.reinitialisations, 1);
}

TEST(LiveParameter, SpringStiffnessChangeMatchesSplicedRunsAndClosedForm) {
  const double m = 2.0, k1 = 50.0, k2 = 200.0, b = 1.2, x0 = 0.1, tc = 1.05, end = 3.0, h = 0.05;
  const Trace live = liveRun(oscillator(m, k1, b, x0, 0.0), tightOptions(end, h), "k", tc, k2);
  const Trace first = runModel(oscillator(m, k1, b, x0, 0.0), tightOptions(tc, h), withLive("k"));
  SolverOptions rest = tightOptions(end, h);
  rest.startTime = tc;
  const Trace second = runModel(
      oscillator(m, k2, b, first.outputs.back()[0], first.outputs.back()[1]), rest, withLive("k"));
  const double pScale = x0 * std::sqrt(k2 * m);
  expectSpliced(live, first, second, tc, {x0, pScale});
  // closed form: damped oscillation from (x0, 0), then from its state at tc with k2
  const auto free = [&](double k, double xs, double vs, double s, double& x, double& v) {
    const double alpha = b / (2 * m), wd = std::sqrt(k / m - alpha * alpha);
    const double A = xs, B = (vs + alpha * xs) / wd, e = std::exp(-alpha * s);
    x = e * (A * std::cos(wd * s) + B * std::sin(wd * s));
    v = e * ((B * wd - alpha * A) * std::cos(wd * s) - (A * wd + alpha * B) * std::sin(wd * s));
  };
  double xc = 0, vc = 0;
  free(k1, x0, 0.0, tc, xc, vc);
  for (std::size_t i = 0; i < live.time.size(); ++i) {
    const double t = live.time[i];
    double x = 0, v = 0;
    if (t <= tc + 1e-12) {
      free(k1, x0, 0.0, t, x, v);
    } else {
      free(k2, xc, vc, t - tc, x, v);
    }
    // 40 periods of global error at rtol 1e-8
    EXPECT_NEAR(live.outputs[i][0], x, 1e-6 * x0) << "x at t = " << t;
    EXPECT_NEAR(live.outputs[i][1], m * v, 1e-6 * pScale) << "p at t = " << t;
  }
}

TEST(LiveParameter, UnchangedLiveParameterGivesTheFoldedRun) {
  const Model model = oscillator(2.0, 50.0, 1.2, 0.1, 0.0);
  CompileOptions compile;
  compile.liveParameters = {"k", "m"};
  const CompiledModel compiled = compileModel(model, compile);
  EXPECT_EQ(compiled.info().liveParameters, (std::vector<std::string>{"k", "m"}));
  const Trace live = runModel(model, tightOptions(2.0, 0.1), compile);
  const Trace folded = runModel(model, tightOptions(2.0, 0.1));
  expectSameOutputs(live, folded, "live k and m, unchanged");
  EXPECT_EQ(live.result.run.statistics.reinitialisations, 0);
}

TEST(LiveParameter, ModelDaeNamesAndChecksItsLiveParameters) {
  CompileOptions compile;
  compile.liveParameters = {"b"};
  const CompiledModel compiled = compileModel(oscillator(2.0, 50.0, 1.2, 0.1, 0.0), compile);
  ModelDae dae(compiled);
  ASSERT_EQ(dae.liveParameterCount(), 1u);
  EXPECT_EQ(dae.liveParameterName(0), "b");
  EXPECT_EQ(dae.liveParameter(0), 1.2);
  EXPECT_FALSE(dae.takeInputChange());
  dae.setLiveParameter(0, 1.2);  // the same value: no restart
  EXPECT_FALSE(dae.takeInputChange());
  dae.setLiveParameter(0, 3.0);
  EXPECT_EQ(dae.liveParameter(0), 3.0);
  EXPECT_TRUE(dae.takeInputChange());
  EXPECT_FALSE(dae.takeInputChange());
  try {
    dae.setLiveParameter(0, std::numeric_limits<double>::quiet_NaN());
    FAIL() << "a NaN was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "live parameter 'b' cannot be set to nan");
  }
  try {
    dae.liveParameterIndex("k");
    FAIL() << "k is not live";
  } catch (const std::out_of_range& e) {
    EXPECT_STREQ(e.what(), "'k' is not a live parameter");
  }
}

std::string compileError(const Model& model, const std::vector<std::string>& live) {
  CompileOptions compile;
  compile.liveParameters = live;
  try {
    compileModel(model, compile);
  } catch (const bondgraph::ModelError& e) {
    return e.what();
  }
  return "(compiled)";
}

TEST(LiveParameter, StructuralParametersAreRefused) {
  // a start value is fixed before the run
  EXPECT_NE(compileError(oscillator(2.0, 50.0, 1.2, 0.1, 0.0), {"x0"})
                .find("<component name=\"Spring\">: property 'q0' needs a number fixed before the "
                      "run, so parameter 'x0' cannot be live"),
            std::string::npos)
      << compileError(oscillator(2.0, 50.0, 1.2, 0.1, 0.0), {"x0"});
  // a rigid gear's ratio is in the constraint that index reduction differentiates
  const Model gear = dcMotorGearLoad(12, 2, 0.5, 0.01, 0.002, 0.25, 0.4, 0.05);
  const std::string gearError = compileError(gear, {"n"});
  EXPECT_NE(gearError.find("parameter 'n' cannot be live: index reduction differentiates the "
                           "constraint '"),
            std::string::npos)
      << gearError;
  EXPECT_NE(gearError.find("a change would make the states jump"), std::string::npos) << gearError;
  // an unknown name
  EXPECT_NE(compileError(gear, {"Nope.x"}).find("unknown live parameter 'Nope.x'"),
            std::string::npos)
      << compileError(gear, {"Nope.x"});
  // the same model's other parameters can be live
  EXPECT_EQ(compileError(gear, {"U", "Ra"}), "(compiled)");
}

}  // namespace
}  // namespace bondsim::dae::test
