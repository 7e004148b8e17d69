// IdaSolver root finding: a sector index that switches at theta = k*pi/3, with IDAReInit
#include <bondsim/dae/ida_solver.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "test_systems.h"

namespace bondsim::dae {
namespace {

constexpr double kSector = std::numbers::pi / 3.0;

struct Crossing {
  double t;
  int sector;  // index after the crossing
};

// theta = A cos t crosses b = m*pi/3 at t = +-acos(b/A) + 2 pi n
std::vector<Crossing> expectedCrossings(double amplitude, double endTime) {
  std::vector<Crossing> crossings;
  const int maxM = static_cast<int>(std::floor(amplitude / kSector));
  for (int m = -maxM; m <= maxM; ++m) {
    const double phase = std::acos(m * kSector / amplitude);
    for (double base = 0.0; base < endTime; base += 2.0 * std::numbers::pi) {
      if (base + phase < endTime) crossings.push_back({base + phase, m - 1});  // falling
      const double rising = base + 2.0 * std::numbers::pi - phase;
      if (rising < endTime) crossings.push_back({rising, m});
    }
  }
  std::sort(crossings.begin(), crossings.end(),
            [](const Crossing& a, const Crossing& b) { return a.t < b.t; });
  return crossings;
}

TEST(IdaSolverRoots, EverySectorCrossingIsFoundAtTheRightTime) {
  const double amplitude = 2.5;
  test::SectorOscillator system(amplitude);
  SolverOptions options;
  options.endTime = 20.0;
  options.outputInterval = 0.05;
  options.relativeTolerance = 1e-9;
  options.absoluteTolerance = 1e-11;
  IdaSolver solver(system, options);
  int badSectorOutputs = 0;
  const RunResult result =
      solver.run([&](double t, std::span<const double> w, std::span<const double>) {
        // the algebraic s follows the sector index after every IDAReInit + IDACalcIC
        if (std::abs(w[4] - system.sector()) > 1e-9) ++badSectorOutputs;
        const double theta = amplitude * std::cos(t);
        if (std::abs(theta / kSector - std::round(theta / kSector)) > 1e-3 &&
            static_cast<int>(std::floor(theta / kSector)) != system.sector()) {
          ++badSectorOutputs;
        }
        return true;
      });
  EXPECT_EQ(badSectorOutputs, 0);

  const auto expected = expectedCrossings(amplitude, options.endTime);
  const auto& found = system.switches();
  ASSERT_EQ(found.size(), expected.size());
  ASSERT_GT(found.size(), 10u);
  for (std::size_t i = 0; i < found.size(); ++i) {
    EXPECT_NEAR(found[i].first, expected[i].t, 1e-6) << "crossing " << i;
    EXPECT_EQ(found[i].second, expected[i].sector) << "crossing " << i;
  }
  EXPECT_EQ(result.statistics.rootEvents, static_cast<long>(expected.size()));
  EXPECT_EQ(result.statistics.reinitialisations, static_cast<long>(expected.size()));
  EXPECT_EQ(result.finalTime, options.endTime);
}

// variations of the sector hook for the failure and stop paths
class SectorVariant : public test::SectorOscillator {
 public:
  enum class Kind { kStopAtFirst, kThrows, kForgetsReinit };
  explicit SectorVariant(Kind kind) : SectorOscillator(2.5), kind_(kind) {}
  RootResponse onRoot(double t, std::span<const int> found, std::span<double> w,
                      std::span<double> wdot) override {
    const RootResponse response = SectorOscillator::onRoot(t, found, w, wdot);
    if (kind_ == Kind::kThrows) throw std::runtime_error("sector table missing");
    if (kind_ == Kind::kStopAtFirst) return RootResponse::kStop;
    return response == RootResponse::kReinitialise ? RootResponse::kContinue : response;
  }

 private:
  Kind kind_;
};

SolverOptions sectorOptions() {
  SolverOptions options;
  options.endTime = 5.0;
  options.outputInterval = 0.05;
  options.relativeTolerance = 1e-9;
  options.absoluteTolerance = 1e-11;
  return options;
}

TEST(IdaSolverRoots, OnRootCanStopTheRunAtTheRootTime) {
  SectorVariant system(SectorVariant::Kind::kStopAtFirst);
  IdaSolver solver(system, sectorOptions());
  double lastOutput = -1.0;
  const RunResult result =
      solver.run([&](double t, std::span<const double>, std::span<const double>) {
        lastOutput = t;
        return true;
      });
  const double firstCrossing = std::acos(2.0 * kSector / 2.5);
  EXPECT_TRUE(result.stoppedEarly);
  EXPECT_NEAR(result.finalTime, firstCrossing, 1e-7);
  EXPECT_LT(lastOutput, firstCrossing);
  EXPECT_EQ(result.statistics.rootEvents, 1);
  EXPECT_EQ(result.statistics.reinitialisations, 0);
}

TEST(IdaSolverRoots, ThrowingHookBecomesSolverErrorWithTime) {
  SectorVariant system(SectorVariant::Kind::kThrows);
  IdaSolver solver(system, sectorOptions());
  try {
    solver.run({});
    FAIL() << "expected a SolverError";
  } catch (const SolverError& error) {
    EXPECT_NEAR(error.time(), std::acos(2.0 * kSector / 2.5), 1e-7);
    EXPECT_NE(std::string(error.what()).find("event at t = 0.57"), std::string::npos)
        << error.what();
    EXPECT_NE(std::string(error.what()).find("sector table missing"), std::string::npos);
  }
}

TEST(IdaSolverRoots, DiscreteChangeWithoutReinitIsBlamedOnTheAlgebraicUnknown) {
  // s must jump with the sector; without IDAReInit + IDACalcIC the error test fails
  SectorVariant system(SectorVariant::Kind::kForgetsReinit);
  IdaSolver solver(system, sectorOptions());
  try {
    solver.run({});
    FAIL() << "expected a SolverError";
  } catch (const SolverError& error) {
    EXPECT_EQ(error.flagName(), "IDA_ERR_FAIL");
    ASSERT_FALSE(error.suspectUnknowns().empty());
    EXPECT_EQ(error.suspectUnknowns().front().name, "w[4]");
    EXPECT_NE(std::string(error.what()).find("largest weighted local errors: w[4] ("),
              std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace bondsim::dae
