// IdaSolver failure paths: the SolverError names the time, IDA's flag and the components
#include <bondsim/dae/ida_solver.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "test_systems.h"

namespace bondsim::dae {
namespace {

using ::testing::HasSubstr;

std::string shortest(double value) {
  std::array<char, 64> buffer{};
  const auto end = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value).ptr;
  return {buffer.data(), end};
}

// x' = z, z = source(t), with the behaviour of source chosen per test
class TwoUnknownSystem : public DaeSystem {
 public:
  enum class Kind { kNanAfterHalf, kThrowsAfterPointThree, kBlowUp, kSingular, kNoRootAfterHalf };
  explicit TwoUnknownSystem(Kind kind) : kind_(kind) {}
  std::size_t size() const override { return 2; }
  std::vector<bool> differentialMask() const override { return {true, false}; }
  void initialValues(std::span<double> w, std::span<double> wdot) const override {
    w[0] = 1.0;
    w[1] = 1.0;
    wdot[0] = 1.0;
    wdot[1] = 0.0;
  }
  void residual(double t, std::span<const double> w, std::span<const double> wdot,
                std::span<double> r) const override {
    r[0] = wdot[0] - w[1];
    switch (kind_) {
      case Kind::kNanAfterHalf:
        r[1] = w[1] - (t > 0.5 ? std::numeric_limits<double>::quiet_NaN() : 1.0);
        break;
      case Kind::kThrowsAfterPointThree:
        if (t > 0.3) throw std::runtime_error("table lookup out of range");
        r[1] = w[1] - 1.0;
        break;
      case Kind::kBlowUp:
        r[1] = w[1] - w[0] * w[0];  // x = 1 / (1 - t)
        break;
      case Kind::kSingular:
        r[1] = 0.0 * w[1];  // z is not determined
        break;
      case Kind::kNoRootAfterHalf:
        // exactly solved up to t = 0.5, then z^2 + 1 = 0, which no z solves
        r[1] = t > 0.5 ? w[1] * w[1] + 1.0 : w[1] - 1.0;
        break;
    }
  }
  bool hasAnalyticJacobian() const override { return true; }
  const SparsePattern& jacobianPattern() const override { return pattern_; }
  void jacobian(double t, std::span<const double> w, std::span<const double>, double cj,
                std::span<double> values) const override {
    // column x: (0, cj), (1, d r1/dx); column z: (0, -1), (1, d r1/dz)
    values[0] = cj;
    values[1] = kind_ == Kind::kBlowUp ? -2.0 * w[0] : 0.0;
    values[2] = -1.0;
    values[3] = kind_ == Kind::kSingular                     ? 0.0
                : kind_ == Kind::kNoRootAfterHalf && t > 0.5 ? 2.0 * w[1]
                                                             : 1.0;
  }
  std::string unknownName(std::size_t i) const override { return i == 0 ? "x" : "z"; }
  std::string equationName(std::size_t i) const override { return i == 0 ? "x' = z" : "source"; }

 private:
  Kind kind_;
  SparsePattern pattern_ = SparsePattern::dense(2, 2);
};

SolverError runExpectingFailure(TwoUnknownSystem::Kind kind, JacobianMode mode) {
  TwoUnknownSystem system(kind);
  SolverOptions options;
  options.endTime = 2.0;
  options.outputInterval = 0.1;
  options.jacobian = mode;
  try {
    IdaSolver solver(system, options);
    solver.run({});
  } catch (const SolverError& error) {
    return error;
  }
  ADD_FAILURE() << "the run did not fail";
  return SolverError("no failure", 0.0);
}

TEST(IdaSolverError, NonFiniteResidualNamesTimeFlagAndEquation) {
  const SolverError error =
      runExpectingFailure(TwoUnknownSystem::Kind::kNanAfterHalf, JacobianMode::kAnalyticSparseKlu);
  EXPECT_FALSE(error.flagName().empty());
  EXPECT_THAT(error.flagName(), HasSubstr("IDA_"));
  EXPECT_THAT(error.what(), HasSubstr(error.flagName()));
  EXPECT_THAT(error.what(), HasSubstr("IDASolve at t = " + shortest(error.time())));
  EXPECT_GT(error.time(), 0.4);
  EXPECT_LE(error.time(), 0.5);
  EXPECT_THAT(error.what(), HasSubstr("residual of equation 'source' is nan"));
}

TEST(IdaSolverError, ThrowingResidualBecomesResFail) {
  const SolverError error = runExpectingFailure(TwoUnknownSystem::Kind::kThrowsAfterPointThree,
                                                JacobianMode::kAnalyticSparseKlu);
  EXPECT_EQ(error.flagName(), "IDA_RES_FAIL");
  EXPECT_THAT(error.what(), HasSubstr("IDA_RES_FAIL"));
  EXPECT_THAT(error.what(), HasSubstr("residual threw: table lookup out of range"));
  EXPECT_THAT(error.what(), HasSubstr("t = " + shortest(error.time())));
  EXPECT_LE(error.time(), 0.3);
}

TEST(IdaSolverError, BlowUpNamesTheGrowingUnknown) {
  const SolverError error =
      runExpectingFailure(TwoUnknownSystem::Kind::kBlowUp, JacobianMode::kDenseDifferenceQuotient);
  EXPECT_THAT(error.what(), HasSubstr(error.flagName()));
  EXPECT_THAT(error.what(), HasSubstr("t = " + shortest(error.time())));
  EXPECT_GT(error.time(), 0.9);
  EXPECT_LT(error.time(), 1.0);
  ASSERT_FALSE(error.suspectUnknowns().empty());
  EXPECT_THAT(
      error.what(),
      HasSubstr("largest weighted local errors: " + error.suspectUnknowns().front().name + " ("));
  EXPECT_THAT(error.what(), HasSubstr("largest residuals: "));
}

TEST(IdaSolverError, AFailureAfterExactStepsNamesTheEquationOfTheStepTriedLast) {
  // every accepted step leaves both residuals and errors at zero: the step past them is to blame
  const SolverError error = runExpectingFailure(TwoUnknownSystem::Kind::kNoRootAfterHalf,
                                                JacobianMode::kAnalyticSparseKlu);
  EXPECT_GT(error.time(), 0.45);
  EXPECT_LT(error.time(), 0.55);
  // IDA creeps up to t = 0.5 in ever shorter steps until it gives up (IDA_TOO_MUCH_WORK)
  EXPECT_THAT(error.what(), HasSubstr("largest residuals of the step tried last (to t = 0.5"));
  EXPECT_THAT(error.what(), HasSubstr("): source ("));
  ASSERT_FALSE(error.suspectEquations().empty());
  EXPECT_EQ(error.suspectEquations().front().name, "source");
  EXPECT_GE(error.suspectEquations().front().value, 1.0);
}

TEST(IdaSolverError, SingularJacobianFailsInCalcIc) {
  const SolverError error =
      runExpectingFailure(TwoUnknownSystem::Kind::kSingular, JacobianMode::kAnalyticSparseKlu);
  EXPECT_EQ(error.time(), 0.0);
  EXPECT_EQ(error.flagName(), "IDA_LSETUP_FAIL");
  EXPECT_THAT(error.what(), HasSubstr("IDA failed in IDACalcIC at t = 0: IDA_LSETUP_FAIL"));
  EXPECT_THAT(error.what(), HasSubstr("equations with an all-zero Jacobian row: source"));
}

TEST(IdaSolverError, KluNeedsAnAnalyticJacobian) {
  class NoJacobian : public DaeSystem {
   public:
    std::size_t size() const override { return 1; }
    std::vector<bool> differentialMask() const override { return {true}; }
    void initialValues(std::span<double> w, std::span<double> wdot) const override {
      w[0] = wdot[0] = 0.0;
    }
    void residual(double, std::span<const double>, std::span<const double> wdot,
                  std::span<double> r) const override {
      r[0] = wdot[0] - 1.0;
    }
  } system;
  SolverOptions options;
  try {
    IdaSolver solver(system, options);
    FAIL() << "expected a SolverError";
  } catch (const SolverError& error) {
    EXPECT_THAT(error.what(), HasSubstr("needs a system with an analytic Jacobian"));
  }
  options.jacobian = JacobianMode::kDenseDifferenceQuotient;
  IdaSolver solver(system, options);
  const RunResult result = solver.run({});
  EXPECT_EQ(result.finalTime, 1.0);
}

TEST(IdaSolverError, BadOptionsAreRejectedByName) {
  test::MassSpringDamper system(test::MsdParameters{});
  SolverOptions options;
  options.endTime = -1.0;
  try {
    IdaSolver solver(system, options);
    FAIL() << "expected a SolverError";
  } catch (const SolverError& error) {
    EXPECT_THAT(error.what(), HasSubstr("SolverOptions.endTime = -1 is invalid"));
    EXPECT_TRUE(error.flagName().empty());
  }
}

}  // namespace
}  // namespace bondsim::dae
