// the Gauss-Kronrod pair: exact on polynomials to its degree, checked against the closed form
// integral of x^d, and its error estimate zero while the Gauss rule is exact too
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "gauss_kronrod.h"

namespace bondsim::dae::test {
namespace {

using detail::KronrodRule;

// integral of x^d over [a, b] by the rule, with its error estimate
void integrateMonomial(const KronrodRule& rule, int d, double a, double b, double& sum,
                       double& error, int& calls) {
  std::vector<double> s(1), e(1), m(1), scratch;
  calls = 0;
  detail::kronrodPanel(
      rule,
      [&](double t, std::span<double> out) {
        ++calls;
        out[0] = std::pow(t, d);
      },
      a, b, s, e, m, scratch);
  sum = s[0];
  error = e[0];
}

double exact(int d, double a, double b) {
  return (std::pow(b, d + 1) - std::pow(a, d + 1)) / (d + 1);
}

TEST(GaussKronrod, FifteenPointsAreExactToDegreeTwentyTwoAndTheirGaussRuleToThirteen) {
  for (int d = 0; d <= 22; ++d) {
    double sum = 0, error = 0;
    int calls = 0;
    integrateMonomial(detail::kKronrod15, d, -1.0, 3.0, sum, error, calls);
    EXPECT_EQ(calls, 15);
    const double scale = std::pow(3.0, d + 1);
    EXPECT_NEAR(sum, exact(d, -1.0, 3.0), 1e-13 * scale) << "degree " << d;
    // the estimate is the 7-point Gauss rule's error: zero up to degree 13, not beyond
    if (d <= 13) {
      EXPECT_LT(error, 1e-13 * scale) << "degree " << d;
    } else {
      EXPECT_GT(error, 1e-9 * scale) << "degree " << d;
    }
  }
}

TEST(GaussKronrod, MagnitudeIsTheIntegralOfTheAbsoluteValue) {
  // a negative rate and a positive one side by side: -(1 + t^2) and 2t over [0, 1]
  std::vector<double> s(2), e(2), m(2), scratch;
  detail::kronrodPanel(
      detail::kKronrod15,
      [](double t, std::span<double> out) {
        out[0] = -(1.0 + t * t);
        out[1] = 2.0 * t;
      },
      0.0, 1.0, s, e, m, scratch);
  EXPECT_NEAR(s[0], -4.0 / 3.0, 1e-15);
  EXPECT_NEAR(m[0], 4.0 / 3.0, 1e-15);
  EXPECT_NEAR(s[1], 1.0, 1e-15);
  EXPECT_NEAR(m[1], 1.0, 1e-15);
}

}  // namespace
}  // namespace bondsim::dae::test
