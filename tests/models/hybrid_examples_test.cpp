// the models of models/examples/hybrid against closed forms or independent references, at the
// files' own tolerances (rtol 1e-8), with trivial-equation elimination on and off: steps already
// on at t = 0, drag that starts at its kink, an orifice whose flow reverses, valves in series,
// a rectifier's diode and Coulomb friction that sticks
#include <gtest/gtest.h>

#include <bondsim/bondgraph/model_io.h>
#include <bondsim/dae/compiled_model.h>
#include <bondsim/dae/model_dae.h>
#include <bondsim/dae/simulation.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "example_run.h"

namespace bondsim::models::test {
namespace {

class HybridExample : public ::testing::TestWithParam<bool> {};

TEST_P(HybridExample, StepsAlreadyOnAtZeroChargeEveryCircuit) {
  const ExampleRun run = runExample("hybrid/steps_at_zero.bgm", GetParam());
  const double u0 = 10.0;
  for (const char* k : {"1", "2", "3"}) {
    expectFollows(
        run, std::string("uC") + k, [&](double t) { return u0 * (1 - std::exp(-t)); }, u0);
    // from the first row on the source is on (its right limit at t = 0) and the current the
    // CSV shows is the one that charges the capacitor
    expectFollows(
        run, std::string("e") + k, [&](double) { return u0; }, u0);
    expectFollows(
        run, std::string("i") + k, [&](double t) { return u0 * std::exp(-t); }, u0);
  }
}

TEST_P(HybridExample, QuadraticDragFromRestAndThroughTheTurningPoint) {
  const ExampleRun run = runExample("hybrid/quadratic_drag.bgm", GetParam());
  const double m = 1, g = 9.81, cd = 0.5, v0 = 10;
  const double vt = std::sqrt(m * g / cd);
  const double t1 = vt / g * std::atan(v0 / vt);
  expectFollows(
      run, "v1", [&](double t) { return -vt * std::tanh(g * t / vt); }, vt);
  const auto thrown = [&](double t) {
    return t < t1 ? vt * std::tan(std::atan(v0 / vt) - g * t / vt)
                  : -vt * std::tanh(g * (t - t1) / vt);
  };
  expectFollows(run, "v2", thrown, v0 + vt);
  // the drag the CSV shows opposes the velocity the run integrated
  expectFollows(
      run, "drag2", [&](double t) { return cd * thrown(t) * std::abs(thrown(t)); }, cd * v0 * v0);
}

// without elimination the orifice flow's aliases at the junctions leave the error test too: at
// the crossing the flow has an unbounded slope in time
TEST_P(HybridExample, TwoTanksWhoseLevelsCrossInBothWritings) {
  const ExampleRun run = runExample("hybrid/two_tanks.bgm", GetParam());
  const double cv = 1, cv2 = 0.5, qin = 1, area = 1;
  const auto orifice = [](double c, double e) {
    return c * (e > 0 ? 1.0 : (e < 0 ? -1.0 : 0.0)) * std::sqrt(std::abs(e));
  };
  const std::function<std::array<double, 2>(double, const std::array<double, 2>&)> f =
      [&](double, const std::array<double, 2>& p) {
        const double q = orifice(cv, p[0] - p[1]);
        return std::array<double, 2>{(qin - q) / area, (q - orifice(cv2, p[1])) / area};
      };
  // the reference, checked against itself at twice the step
  const auto fine = rk4<2>(f, {0.5, 4.0}, 1e-5, run.time);
  const auto coarse = rk4<2>(f, {0.5, 4.0}, 2e-5, run.time);
  for (std::size_t i = 0; i < fine.size(); ++i) {
    ASSERT_NEAR(fine[i][0], coarse[i][0], 1e-8) << run.time[i];
    ASSERT_NEAR(fine[i][1], coarse[i][1], 1e-8) << run.time[i];
  }
  bool crossed = false;
  for (const auto& p : fine) crossed = crossed || p[0] > p[1];
  ASSERT_TRUE(crossed) << "the levels must cross";
  const auto at = [&](std::size_t k) {
    return [&, k](double t) {
      const auto i = static_cast<std::size_t>(
          std::lower_bound(run.time.begin(), run.time.end(), t - 1e-12) - run.time.begin());
      return fine[i][k];
    };
  };
  for (const char* system : {"A", "B"}) {
    expectFollows(run, std::string("p1") + system, at(0), 5.0);
    expectFollows(run, std::string("p2") + system, at(1), 5.0);
    // the flow the CSV shows is the orifice law of the levels the run integrated (the same
    // mode), to the interpolation's accuracy; against the reference, near the reversal the law
    // would amplify the levels' error without bound
    const std::vector<double> p1 = run.column(std::string("p1") + system);
    const std::vector<double> p2 = run.column(std::string("p2") + system);
    const std::vector<double> q = run.column(std::string("q") + system);
    for (std::size_t i = 0; i < q.size(); ++i)
      EXPECT_NEAR(q[i], orifice(cv, p1[i] - p2[i]), 10 * run.rtol * 2.0)
          << system << " at " << run.time[i];
  }
}

TEST_P(HybridExample, ValvesInSeriesFillTheTank) {
  const ExampleRun run = runExample("hybrid/valves_in_series.bgm", GetParam());
  const double p0 = 4, ca = 1, cb = 2, ct = 1;
  const double ceq = ca * cb / std::sqrt(ca * ca + cb * cb);
  const auto root = [&](double t) { return std::sqrt(p0) - ceq * t / (2 * ct); };
  expectFollows(
      run, "p", [&](double t) { return p0 - root(t) * root(t); }, p0);
  expectFollows(
      run, "f", [&](double t) { return ceq * root(t); }, ceq * std::sqrt(p0));
  expectFollows(
      run, "dpA", [&](double t) { return std::pow(ceq * root(t) / ca, 2); }, p0);
  expectFollows(
      run, "dpB", [&](double t) { return std::pow(ceq * root(t) / cb, 2); }, p0);
}

/// The rectifier's capacitor voltage: each diode mode is u' = -a u + b sin(w t), solved
/// exactly; the mode switches where U0 sin(w t) - u crosses zero (bisection on the exact form).
std::vector<double> rectifierReference(const std::vector<double>& times) {
  const double u0 = 10, w = 314.1592653589793, ron = 1, goff = 1e-6, cap = 1e-4, rl = 100;
  const auto coefficients = [&](bool on, double& a, double& b) {
    const double g = on ? 1 / ron : goff;
    a = (g + 1 / rl) / cap;
    b = u0 * g / cap;
  };
  const auto particular = [&](double a, double b, double t) {
    return b * (a * std::sin(w * t) - w * std::cos(w * t)) / (a * a + w * w);
  };
  const auto exact = [&](bool on, double t0, double x0, double t) {
    double a = 0, b = 0;
    coefficients(on, a, b);
    return particular(a, b, t) + (x0 - particular(a, b, t0)) * std::exp(-a * (t - t0));
  };
  const auto gap = [&](bool on, double t0, double x0, double t) {
    return u0 * std::sin(w * t) - exact(on, t0, x0, t);
  };
  std::vector<double> out;
  bool on = true;  // at t = 0 the source and the capacitor are both at 0 and the source rises
  double t0 = 0.0, x0 = 0.0;
  const double dt = 1e-7;
  double t = 0.0;
  std::size_t next = 0;
  while (next < times.size()) {
    const double t1 = t + dt;
    // a switch inside (t, t1]: the gap changes sign (ignore the start of the segment)
    if (t > t0 && (gap(on, t0, x0, t1) > 0) != on) {
      double lo = t, hi = t1;
      for (int i = 0; i < 80; ++i) {
        const double mid = (lo + hi) / 2;
        ((gap(on, t0, x0, mid) > 0) == on ? lo : hi) = mid;
      }
      x0 = exact(on, t0, x0, hi);
      t0 = hi;
      on = !on;
    }
    while (next < times.size() && times[next] <= t1 + 1e-15) {
      out.push_back(exact(on, t0, x0, times[next]));
      ++next;
    }
    t = t1;
  }
  return out;
}

TEST_P(HybridExample, HalfWaveRectifierFollowsThePiecewiseExactSolution) {
  const ExampleRun run = runExample("hybrid/half_wave_rectifier.bgm", GetParam());
  const std::vector<double> reference = rectifierReference(run.time);
  const auto at = [&](double t) {
    const auto i = static_cast<std::size_t>(
        std::lower_bound(run.time.begin(), run.time.end(), t - 1e-15) - run.time.begin());
    return reference[i];
  };
  expectFollows(run, "u", at, 10.0);
  std::printf("  rectifier: %ld events, %ld steps\n", run.result.events,
              run.result.run.statistics.steps);
  EXPECT_EQ(run.result.events, 5);  // off, on, off, on, off (on from the start)
}

TEST_P(HybridExample, CoulombFrictionSticksWithoutChattering) {
  const ExampleRun run = runExample("hybrid/coulomb_friction.bgm", GetParam());
  const double m = 2, fc = 4, v0 = 1.5;
  const double ts = m * v0 / fc;
  expectFollows(
      run, "v", [&](double t) { return t < ts ? v0 - fc * t / m : 0.0; }, v0);
  expectFollows(
      run, "x",
      [&](double t) {
        const double s = std::min(t, ts);
        return v0 * s - fc * s * s / (2 * m);
      },
      m * v0 * v0 / (2 * fc));
  // stuck: the friction the CSV shows is the one the integration used, zero
  const std::vector<double> friction = run.column("friction");
  for (std::size_t i = 0; i < friction.size(); ++i) {
    if (run.time[i] > ts + 1e-6) {
      EXPECT_EQ(friction[i], 0.0) << run.time[i];
    } else if (run.time[i] < ts - 1e-6) {
      EXPECT_EQ(friction[i], fc) << run.time[i];
    }
  }
  EXPECT_LE(run.result.events, 3);
}

INSTANTIATE_TEST_SUITE_P(Elimination, HybridExample, ::testing::Bool(),
                         [](const ::testing::TestParamInfo<bool>& info) {
                           return info.param ? "eliminated" : "not_eliminated";
                         });

/// A mass at rest with Coulomb friction Fc sign(v), pushed by F0 (F0 is a parameter).
std::string pushedMass(double f0) {
  return R"xml(<?xml version="1.0" encoding="UTF-8"?>
<bondgraph version="1" name="pushed_mass">
  <parameter name="m" value="2"/>
  <parameter name="Fc" value="4"/>
  <parameter name="F0" value=")xml" +
         std::to_string(f0) + R"xml("/>
  <document>
    <component name="Push" kind="SE" x="0" y="0">
      <property name="e" value="F0"/>
    </component>
    <component name="J" kind="1" x="160" y="0">
      <port name="a" kind="power" direction="in" side="left" offset="0.5"/>
      <port name="m" kind="power" direction="out" side="top" offset="0.5"/>
      <port name="r" kind="power" direction="out" side="right" offset="0.5"/>
    </component>
    <component name="Mass" kind="I" x="160" y="160">
      <property name="f" value="p/m"/>
    </component>
    <component name="Friction" kind="R" x="320" y="0">
      <property name="e" value="Fc*sign(f)"/>
    </component>
    <bond from="Push.p" to="J.a"/>
    <bond from="J.m" to="Mass.p"/>
    <bond from="J.r" to="Friction.p"/>
  </document>
  <output name="v" expression="Mass.f"/>
</bondgraph>
)xml";
}

dae::SolverOptions shortRun() {
  dae::SolverOptions options;
  options.endTime = 1.0;
  options.outputInterval = 0.1;
  options.relativeTolerance = 1e-8;
  options.absoluteTolerance = 1e-10;
  return options;
}

TEST(HybridSemantics, AModeOnItsBoundaryAtTheStartTakesTheSideTheMotionGoesTo) {
  // at rest, pushed harder than the friction: sign(0) = 0 would give v' = F0/m, but the motion
  // leaves v = 0 upward, so the friction acts from t = 0 and v = (F0 - Fc) t / m
  for (bool eliminate : {true, false}) {
    dae::CompileOptions compile;
    compile.eliminateTrivialEquations = eliminate;
    const dae::CompiledModel model =
        dae::compileModel(bondgraph::readModelString(pushedMass(6.0), "pushed.bgm"), compile);
    dae::simulate(model, shortRun(), [&](const dae::OutputRow& row) {
      EXPECT_NEAR(row.outputs[0], (6.0 - 4.0) * row.time / 2.0, 1e-7) << row.time;
      return true;
    });
  }
}

TEST(HybridSemantics, AStuckSignThatNoModeCanHoldIsReportedAsChattering) {
  // pushed by less than the friction from rest: +1 drives it back, -1 forward, and 0 (no
  // friction) lets the push move it; a sliding mode the model does not describe
  const dae::CompiledModel model =
      dae::compileModel(bondgraph::readModelString(pushedMass(2.0), "pushed.bgm"));
  try {
    dae::simulate(model, shortRun(), [](const dae::OutputRow&) { return true; });
    FAIL() << "expected a chattering error";
  } catch (const std::exception& e) {
    const std::string text = e.what();
    EXPECT_NE(text.find("'sign(Friction.f)' of component 'Friction' chatters"), std::string::npos)
        << text;
    EXPECT_NE(text.find("neither branch is consistent"), std::string::npos) << text;
  }
}

/// Runs a model whose outputs are a step at t = 0.5 and its integrals (any after the first),
/// checking every row: the step's value after the switch from t = 0.5 on; counts the rows.
dae::SimulationResult expectStepAtHalf(const dae::CompiledModel& model,
                                       const dae::SolverOptions& options, int& rows) {
  return dae::simulate(model, options, [&](const dae::OutputRow& row) {
    ++rows;
    const bool on = row.time >= 0.5 - 1e-12;
    EXPECT_EQ(row.outputs[0], on ? 1.0 : 0.0) << row.time;
    for (std::size_t k = 1; k < row.outputs.size(); ++k)
      EXPECT_NEAR(row.outputs[k], on ? row.time - 0.5 : 0.0, 1e-7) << k << " at " << row.time;
    return true;
  });
}

TEST(HybridSemantics, AnEventOnAnOutputTimeShowsTheValueAfterIt) {
  // a step at t = 0.5, an output time: that row holds the value after the switch
  const std::string xml = R"xml(<?xml version="1.0" encoding="UTF-8"?>
<bondgraph version="1" name="step">
  <document>
    <component name="Drive" kind="input" x="0" y="0">
      <property name="y" value="t &gt;= 0.5 ? 1 : 0"/>
    </component>
    <component name="Sum" kind="integrator" x="160" y="0"/>
    <component name="Plot" kind="xt-plot" x="320" y="0">
      <port name="x" kind="in" side="left" offset="0.5"/>
    </component>
    <signal from="Drive.y" to="Sum.u"/>
    <signal from="Sum.y" to="Plot.x"/>
  </document>
  <output name="drive" expression="Drive.y"/>
  <output name="sum" expression="Sum.y"/>
</bondgraph>
)xml";
  const dae::CompiledModel model = dae::compileModel(bondgraph::readModelString(xml, "step.bgm"));
  dae::SolverOptions options = shortRun();
  options.outputInterval = 0.05;
  int rows = 0;
  const auto result = expectStepAtHalf(model, options, rows);
  EXPECT_EQ(rows, 21);
  EXPECT_EQ(result.events, 1);
  // with event rows, the switch adds the row before it and the row after it at t = 0.5
  options.eventRows = true;
  std::vector<std::pair<double, double>> seen;
  dae::simulate(model, options, [&](const dae::OutputRow& row) {
    seen.emplace_back(row.time, row.outputs[0]);
    return true;
  });
  ASSERT_EQ(seen.size(), 22u);
  std::size_t at = 0;
  while (at < seen.size() && seen[at].first < 0.5 - 1e-9) ++at;
  ASSERT_LT(at + 1, seen.size());
  EXPECT_NEAR(seen[at].first, 0.5, 1e-9);
  EXPECT_EQ(seen[at].second, 0.0);
  EXPECT_NEAR(seen[at + 1].first, 0.5, 1e-9);
  EXPECT_EQ(seen[at + 1].second, 1.0);
}

TEST(HybridSemantics, AHeldViewerReplyIsIntegratedAsASampleAndHold) {
  // the reply set at each row holds until the next; the solver restarts at every change, so the
  // integral is the exact sum of the held values times the interval
  const std::string xml = R"xml(<?xml version="1.0" encoding="UTF-8"?>
<bondgraph version="1" name="held_reply">
  <document>
    <component name="Clock" kind="input" x="0" y="0">
      <property name="y" value="t"/>
    </component>
    <component name="Pipe" kind="ipc" x="160" y="0">
      <port name="x" kind="in" side="left" offset="0.5"/>
      <port name="r" kind="out" side="right" offset="0.5"/>
      <property name="joints" value="base/x"/>
      <property name="probes" value="tool.x"/>
    </component>
    <component name="Sum" kind="integrator" x="320" y="0"/>
    <component name="Plot" kind="xt-plot" x="480" y="0">
      <port name="s" kind="in" side="left" offset="0.5"/>
    </component>
    <signal from="Clock.y" to="Pipe.x"/>
    <signal from="Pipe.r" to="Sum.u"/>
    <signal from="Sum.y" to="Plot.s"/>
  </document>
  <output name="sum" expression="Sum.y"/>
</bondgraph>
)xml";
  const dae::CompiledModel model =
      dae::compileModel(bondgraph::readModelString(xml, "held_reply.bgm"));
  dae::SolverOptions options = shortRun();
  options.outputInterval = 0.1;
  int k = 0;
  double exact = 0.0;  // the sample-and-hold integral up to this row
  double held = 0.0;
  dae::simulateWithSystem(model, options, [&](const dae::OutputRow& row, dae::ModelDae& system) {
    EXPECT_NEAR(row.outputs[0], exact, 1e-9) << "row " << k << " at t = " << row.time;
    held = (k + 1) * (k + 1);  // a reply that jumps at every row
    system.setExternalInput(0, held);
    exact += held * 0.1;
    ++k;
    return true;
  });
  EXPECT_EQ(k, 11);
}

TEST(HybridSemantics, AnEventOnAnOutputTimeShowsTheValueAfterItBesideAQuadrature) {
  // the same step with a second, output-only integrator with error-control off: a quadrature,
  // so the run goes one IDA step at a time and interpolates the rows
  const std::string xml = R"xml(<?xml version="1.0" encoding="UTF-8"?>
<bondgraph version="1" name="step_quadrature">
  <document>
    <component name="Drive" kind="input" x="0" y="0">
      <property name="y" value="t &gt;= 0.5 ? 1 : 0"/>
    </component>
    <component name="Split" kind="node" x="160" y="0">
      <port name="u" kind="in" side="left" offset="0.5"/>
      <port name="a" kind="out" side="right" offset="0.3"/>
      <port name="b" kind="out" side="right" offset="0.7"/>
    </component>
    <component name="Sum" kind="integrator" x="320" y="0"/>
    <component name="Area" kind="integrator" x="320" y="160">
      <property name="error-control" value="off"/>
    </component>
    <component name="Plot" kind="xt-plot" x="480" y="0">
      <port name="x" kind="in" side="left" offset="0.3"/>
      <port name="q" kind="in" side="left" offset="0.7"/>
    </component>
    <signal from="Drive.y" to="Split.u"/>
    <signal from="Split.a" to="Sum.u"/>
    <signal from="Split.b" to="Area.u"/>
    <signal from="Sum.y" to="Plot.x"/>
    <signal from="Area.y" to="Plot.q"/>
  </document>
  <output name="drive" expression="Drive.y"/>
  <output name="sum" expression="Sum.y"/>
  <output name="area" expression="Area.y"/>
</bondgraph>
)xml";
  const dae::CompiledModel model =
      dae::compileModel(bondgraph::readModelString(xml, "step_quadrature.bgm"));
  ASSERT_EQ(model.info().quadratures, 1u);
  dae::SolverOptions options = shortRun();
  options.outputInterval = 0.05;
  int rows = 0;
  expectStepAtHalf(model, options, rows);
  EXPECT_EQ(rows, 21);
}

}  // namespace
}  // namespace bondsim::models::test
