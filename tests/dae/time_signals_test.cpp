// integrators of time alone against closed forms: smooth rates, jumps, queries out of order
#include <gtest/gtest.h>

#include <bondsim/dae/nonfinite_check.h>
#include <bondsim/dae/solver_error.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "time_signals.h"

namespace bondsim::dae::detail {
namespace {

std::string nameOf(std::size_t i) {
  return "X" + std::to_string(i);
}

double valueAt(TimeSignals& s, double t, std::size_t i = 0) {
  std::vector<double> x(s.size());
  s.valuesAt(t, x);
  return x[i];
}

TEST(TimeSignals, IntegratesSmoothRatesToRounding) {
  // x0' = cos(3 t), x0(0) = 1; x1' = 2 t, x1(0) = -1
  TimeSignals s(
      {1.0, -1.0},
      [](double t, std::span<double> out) {
        out[0] = std::cos(3 * t);
        out[1] = 2 * t;
      },
      nameOf);
  double worst = 0.0;
  for (double t = 0.0; t <= 50.0; t += 0.0173) {
    worst = std::max(worst, std::abs(valueAt(s, t) - (1.0 + std::sin(3 * t) / 3)));
    EXPECT_NEAR(valueAt(s, t, 1), -1.0 + t * t, 1e-12 * (1 + t * t));
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(TimeSignals, AnswersQueriesBackwardsAndBeforeTheKeptKnots) {
  TimeSignals s(
      {0.0}, [](double t, std::span<double> out) { out[0] = std::exp(-t); }, nameOf);
  // more forward queries than knots are kept, then queries far back and before the start
  for (int k = 1; k <= 1000; ++k) valueAt(s, 0.01 * k);
  for (const double t : {9.995, 3.0, 0.5, 0.0, -0.25}) {
    EXPECT_NEAR(valueAt(s, t), 1.0 - std::exp(-t), 1e-13) << t;
  }
}

TEST(TimeSignals, IntegratesAJumpInsideOneQuery) {
  // a step to 2 at t = 0.3 (and the same from a reset start time)
  TimeSignals s(
      {0.5}, [](double t, std::span<double> out) { out[0] = t >= 0.3 ? 2.0 : 0.0; }, nameOf);
  EXPECT_NEAR(valueAt(s, 1.0), 0.5 + 2.0 * 0.7, 1e-12);
  EXPECT_NEAR(valueAt(s, 0.2), 0.5, 1e-12);
  s.reset(0.3);
  EXPECT_NEAR(valueAt(s, 1.3), 0.5 + 2.0, 1e-12);
}

TEST(TimeSignals, NamesTheIntegratorWhoseRateIsNotFinite) {
  TimeSignals s(
      {0.0, 0.0},
      [](double t, std::span<double> out) {
        out[0] = 1.0;
        out[1] = t > 0.5 ? std::numeric_limits<double>::quiet_NaN() : 0.0;
      },
      nameOf);
  EXPECT_NEAR(valueAt(s, 0.4), 0.4, 1e-14);
  try {
    valueAt(s, 1.0);
    FAIL() << "no error";
  } catch (const NonfiniteValueError& e) {
    EXPECT_NE(std::string(e.what()).find("the input of integrator 'X1' (a function of time alone) "
                                         "is nan at t = "),
              std::string::npos)
        << e.what();
  }
}

TEST(TimeSignals, ARateThatNeverSettlesSpendsTheBudgetWithAMessage) {
  // sin(1/t) near t = 0 oscillates without end: bisection never meets the relative test
  TimeSignals s(
      {0.0},
      [](double t, std::span<double> out) { out[0] = t == 0.0 ? 0.0 : std::sin(1.0 / (t * t)); },
      nameOf);
  try {
    valueAt(s, 1.0);
    FAIL() << "no error";
  } catch (const SolverError& e) {
    EXPECT_NE(std::string(e.what()).find("the integrator of time alone 'X0' did not converge "
                                         "within 200000 rate evaluations"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace bondsim::dae::detail
