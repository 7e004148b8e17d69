// quadratures integrated apart from IDA's unknowns, over each step from its polynomial
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "bondsim/dae/ida_solver.h"
#include "bondsim/dae/solver_error.h"
#include "quadrature_rule.h"
#include "test_systems.h"

namespace bondsim::dae::test {
namespace {

// x' + x = 0, x(0) = 1, with quadratures q0' = x and q1' = (t >= 0.5 ? 1 : 0); optionally a
// root at x = 0.5 that restarts the solver without changing anything
class DecayWithQuadratures : public ConstantJacobianSystem {
 public:
  explicit DecayWithQuadratures(bool restartAtHalf)
      : ConstantJacobianSystem(1, {{0, 0, 1.0, 1.0}}), restart_(restartAtHalf) {}
  std::vector<bool> differentialMask() const override { return {true}; }
  void initialValues(std::span<double> w, std::span<double> wdot) const override {
    w[0] = 1.0;
    wdot[0] = -1.0;
  }
  void residual(double, std::span<const double> w, std::span<const double> wdot,
                std::span<double> r) const override {
    r[0] = wdot[0] + w[0];
  }
  std::size_t quadratureCount() const override { return 2; }
  void initialQuadratures(std::span<double> q) const override {
    std::fill(q.begin(), q.end(), 0.0);
  }
  void quadratureRates(double t, std::span<const double> w, std::span<const double>,
                       std::span<double> rates) const override {
    rates[0] = w[0];
    rates[1] = t >= 0.5 ? 1.0 : 0.0;
  }
  void setQuadratures(std::span<const double> q) override { q_.assign(q.begin(), q.end()); }
  std::size_t rootCount() const override { return restart_ ? 1 : 0; }
  void roots(double, std::span<const double> w, std::span<const double>,
             std::span<double> g) const override {
    g[0] = w[0] - 0.5;
  }
  RootResponse onRoot(double, std::span<const int>, std::span<double>, std::span<double>) override {
    return RootResponse::kReinitialise;
  }
  const std::vector<double>& quadratures() const { return q_; }

 private:
  bool restart_;
  std::vector<double> q_;
};

void expectClosedForms(bool restart) {
  DecayWithQuadratures system(restart);
  SolverOptions options;
  options.endTime = 2.0;
  options.outputInterval = 0.1;
  options.relativeTolerance = 1e-8;
  options.absoluteTolerance = 1e-10;
  IdaSolver solver(system, options);
  int rows = 0;
  const RunResult result = solver.run([&](double t, std::span<const double> w, auto) {
    ++rows;
    EXPECT_NEAR(w[0], std::exp(-t), 1e-7) << "t = " << t;
    EXPECT_NEAR(system.quadratures()[0], 1.0 - std::exp(-t), 1e-7) << "t = " << t;
    EXPECT_NEAR(system.quadratures()[1], std::max(0.0, t - 0.5), 1e-7) << "t = " << t;
    return true;
  });
  EXPECT_EQ(rows, 21);
  EXPECT_EQ(result.statistics.rootEvents, restart ? 1 : 0);
  EXPECT_GT(result.statistics.quadratureEvaluations, 0);
}

TEST(IdaSolverQuadratures, FollowTheirClosedFormsAcrossAJumpInTheRate) {
  expectClosedForms(false);
}

TEST(IdaSolverQuadratures, CarryOnThroughARootRestart) {
  expectClosedForms(true);
}

TEST(QuadratureRule, IntegratesASmoothRateToTheTolerance) {
  detail::QuadratureRule rule(1, 1e-10, 1e-12);
  std::vector<double> q{0.0};
  rule.integrate([](double t, std::span<double> out) { out[0] = std::sin(t); }, 0.0,
                 std::numbers::pi, q);
  EXPECT_NEAR(q[0], 2.0, 1e-9);
}

TEST(QuadratureRule, ResolvesAJumpInsideThePanel) {
  detail::QuadratureRule rule(2, 1e-8, 1e-10);
  const detail::QuadratureRule::Rates step = [](double t, std::span<double> out) {
    out[0] = t < 0.3 ? 0.0 : 2.0;
    out[1] = 1.0;
  };
  std::vector<double> q{1.0, 0.0};
  const long evaluations = rule.integrate(step, 0.0, 1.0, q);
  // the running sums grow: 1 + 2 * 0.7; the jump costs a bisection to 2^-20 of the panel
  EXPECT_NEAR(q[0], 1.0 + 1.4, 2.0 * std::ldexp(1.0, -20));
  EXPECT_NEAR(q[1], 1.0, 1e-12);
  EXPECT_LE(evaluations, 3 + 2 * 2 * 21);
  // the next interval starts where this one ended: its start rates are reused
  EXPECT_EQ(rule.integrate(step, 1.0, 2.0, q), 4);
  EXPECT_NEAR(q[0], 2.4 + 2.0, 2.0 * std::ldexp(1.0, -20));
  EXPECT_NEAR(q[1], 2.0, 1e-12);
}

// the message of the SolverError that running f throws ("" when none)
template <typename F>
std::string solverError(F&& f) {
  try {
    f();
  } catch (const SolverError& e) {
    return e.what();
  }
  return "";
}

TEST(QuadratureRule, ANanRateStopsAtOnceNamingTheQuadratureAndTheTime) {
  // a NaN never meets a tolerance: without the check each interval would bisect to depth 20
  long calls = 0;
  detail::QuadratureRule rule(
      2, 1e-8, 1e-10, [](std::size_t i) { return std::string(i == 0 ? "Work.y" : "Heat.y"); });
  std::vector<double> q{0.0, 0.0};
  const std::string message = solverError([&] {
    rule.integrate(
        [&](double t, std::span<double> out) {
          ++calls;
          out[0] = 1.0;
          out[1] = t >= 0.5 ? std::nan("") : 1.0;
        },
        0.0, 1.0, q);
  });
  EXPECT_EQ(message, "the rate of quadrature 'Heat.y' is nan at t = 0.5 s");
  EXPECT_EQ(calls, 2);  // t = 0, then the midpoint
}

TEST(QuadratureRule, ARateThatNeverConvergesSpendsThePerIntervalBudget) {
  // white noise: no bisection ever agrees with its halves
  detail::QuadratureBudget budget;
  budget.perInterval = 500;
  detail::QuadratureRule rule(
      1, 1e-12, 1e-14, [](std::size_t) { return std::string("Noise.y"); }, budget);
  long calls = 0;
  std::vector<double> q{0.0};
  const std::string message = solverError([&] {
    rule.integrate(
        [&](double t, std::span<double> out) {
          ++calls;
          out[0] = std::sin(1e9 * t) * 1e3;
        },
        0.0, 1.0, q);
  });
  EXPECT_EQ(message,
            "quadrature 'Noise.y' did not converge within 500 rate evaluations over the step "
            "from t = 0 to 1 s");
  EXPECT_EQ(calls, 500);
}

TEST(QuadratureRule, ManyCostlyIntervalsSpendTheOverallBudget) {
  // each interval holds a jump (about 80 evaluations): 20 of them pass a total of 1000
  detail::QuadratureBudget budget;
  budget.total = 1000;
  detail::QuadratureRule rule(
      1, 1e-8, 1e-10, [](std::size_t) { return std::string("Steps.y"); }, budget);
  long calls = 0;
  const detail::QuadratureRule::Rates jumps = [&](double t, std::span<double> out) {
    ++calls;
    out[0] = std::fmod(t, 1.0) < 0.3 ? 0.0 : 1.0;
  };
  std::vector<double> q{0.0};
  int intervals = 0;
  const std::string message = solverError([&] {
    for (; intervals < 100; ++intervals) {
      rule.integrate(jumps, intervals, intervals + 1.0, q);
    }
  });
  EXPECT_EQ(calls, 1000);
  EXPECT_GT(intervals, 5);
  EXPECT_LT(intervals, 100);
  EXPECT_EQ(message, "the quadratures used up their budget of 1000 rate evaluations by t = " +
                         std::to_string(intervals) +
                         " s; the last to miss its tolerance was 'Steps.y'");
}

}  // namespace
}  // namespace bondsim::dae::test
