// pacing parameters, frame times and the statistics helpers (no processes)
#include <gtest/gtest.h>

#include <stdexcept>

#include "bondsim/ipc/pacing.h"

namespace bondsim::ipc {
namespace {

template <typename F>
std::string errorOf(F f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(Pacing, FrameTimesAreKOverFpsNotAccumulated) {
  double accumulated = 0.0;
  bool differs = false;
  for (std::int64_t k = 0; k <= 1000; ++k) {
    EXPECT_EQ(frameTime(k, 20.0), static_cast<double>(k) / 20.0);
    if (accumulated != frameTime(k, 20.0)) differs = true;
    accumulated += 1.0 / 20.0;
  }
  EXPECT_TRUE(differs) << "accumulation would have been exact, the test proves nothing";
  EXPECT_EQ(frameTime(3, 30.0), 0.1);
}

TEST(Pacing, DefaultsAreRealtimeTwentyFpsAndStop) {
  const PacingOptions options;
  EXPECT_EQ(options.fps, 20.0);
  EXPECT_EQ(options.mode, PacingMode::Realtime);
  EXPECT_EQ(options.onViewerLost, ViewerLossPolicy::Stop);
}

TEST(Pacing, WordsParseAndPrint) {
  EXPECT_EQ(parsePacingMode("realtime"), PacingMode::Realtime);
  EXPECT_EQ(parsePacingMode("fast"), PacingMode::Fast);
  EXPECT_EQ(parseViewerLossPolicy("stop"), ViewerLossPolicy::Stop);
  EXPECT_EQ(parseViewerLossPolicy("continue"), ViewerLossPolicy::Continue);
  EXPECT_EQ(toString(PacingMode::Fast), "fast");
  EXPECT_EQ(toString(ViewerLossPolicy::Continue), "continue");
  EXPECT_EQ(errorOf([] { parsePacingMode("Fast"); }),
            "unknown pacing mode 'Fast': use 'realtime' or 'fast'");
  EXPECT_EQ(errorOf([] { parseViewerLossPolicy("pause"); }),
            "unknown viewer-lost policy 'pause': use 'stop' or 'continue'");
}

TEST(Pacing, FrameRateMustBePositiveAndBounded) {
  EXPECT_NO_THROW(validateFps(20.0));
  EXPECT_NO_THROW(validateFps(1000.0));
  EXPECT_EQ(errorOf([] { validateFps(0.0); }),
            "frame rate must be more than 0 and at most 1000 frames per second, got 0");
  EXPECT_EQ(errorOf([] { validateFps(2500.5); }),
            "frame rate must be more than 0 and at most 1000 frames per second, got 2500.5");
  EXPECT_NE(errorOf([] { validateFps(-1.0); }), "no error");
  EXPECT_NE(errorOf([] { validateFps(std::numeric_limits<double>::quiet_NaN()); }), "no error");
}

TEST(Pacing, QuantilesAreNearestRank) {
  EXPECT_EQ(quantile({}, 0.5), 0.0);
  EXPECT_EQ(quantile({4.0}, 0.99), 4.0);
  EXPECT_EQ(quantile({3.0, 1.0, 2.0}, 0.5), 2.0);
  std::vector<double> hundred;
  for (int i = 100; i >= 1; --i) hundred.push_back(i);
  EXPECT_EQ(quantile(hundred, 0.5), 50.0);
  EXPECT_EQ(quantile(hundred, 0.99), 99.0);
  EXPECT_EQ(quantile(hundred, 1.0), 100.0);
}

TEST(Pacing, SummaryReadsTheSameInEveryLocale) {
  PacingStats stats;
  stats.framesSent = 200;
  stats.repliesReceived = 199;
  stats.medianRoundTrip = 31.3e-6;
  stats.p99RoundTrip = 80e-6;
  stats.maxLateness = 0.0004;
  const std::string expected =
      "200 frames sent, 199 replies, 0 skipped; round trip median 31.3 µs, p99 80.0 µs; max "
      "lateness 0.4 ms, 0 frames late";
  EXPECT_EQ(summary(stats), expected);
  if (std::setlocale(LC_NUMERIC, "de_DE.UTF-8") != nullptr) {
    EXPECT_EQ(summary(stats), expected);
    std::setlocale(LC_NUMERIC, "C");
  }
  stats.framesLate = 1;
  EXPECT_NE(summary(stats).find("max lateness 0.4 ms, 1 frame late"), std::string::npos)
      << summary(stats);
  stats.framesLate = 0;
  stats.viewerLost = true;
  stats.lostReason = "the viewer ended the session";
  EXPECT_EQ(summary(stats), expected + "; viewer lost: the viewer ended the session");
}

}  // namespace
}  // namespace bondsim::ipc
