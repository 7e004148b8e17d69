// the viewer's playback without a pipe: FrameGate (Pause, Step, speed) and TimeReadout, driven
// by a clock the test moves (nothing depends on how fast the machine is)
#include <gtest/gtest.h>

#include <stdexcept>

#include "comma_locale.h"
#include "frame_gate.h"
#include "time_readout.h"

namespace bondsim::viewer {
namespace {

using Clock = FrameGate::Clock;
using std::chrono::milliseconds;

const Clock::time_point kStart{std::chrono::seconds(1000)};

TEST(FrameGate, AsSentTakesEveryFrameAtOnce) {
  FrameGate gate;
  EXPECT_EQ(gate.speed(), 0.0);
  for (int k = 0; k < 5; ++k) {
    EXPECT_TRUE(gate.mayTake(kStart));
    gate.taken(0.05 * k, kStart);
  }
  EXPECT_FALSE(gate.nextDue().has_value());
}

TEST(FrameGate, PauseHoldsAndStepReleasesOneFrame) {
  FrameGate gate;
  gate.setPaused(true);
  EXPECT_FALSE(gate.mayTake(kStart));
  EXPECT_FALSE(gate.mayTake(kStart + std::chrono::hours(1)));  // held however long
  gate.step();
  gate.step();
  EXPECT_EQ(gate.pendingSteps(), 2);
  EXPECT_TRUE(gate.mayTake(kStart));
  gate.taken(0.0, kStart);
  EXPECT_TRUE(gate.mayTake(kStart));
  gate.taken(0.05, kStart);
  EXPECT_FALSE(gate.mayTake(kStart + milliseconds(500)));
  EXPECT_TRUE(gate.paused());
  gate.setPaused(false);
  EXPECT_TRUE(gate.mayTake(kStart));
}

TEST(FrameGate, StepWhileRunningPausesFirst) {
  FrameGate gate;
  gate.step();
  EXPECT_TRUE(gate.paused());
  EXPECT_EQ(gate.pendingSteps(), 1);
  gate.taken(0.0, kStart);
  EXPECT_FALSE(gate.mayTake(kStart));
}

TEST(FrameGate, ASpeedFactorSpacesFramesOnTheWallClock) {
  FrameGate gate;
  gate.setSpeed(0.5);  // 0.05 s frames are shown 0.1 s apart
  gate.taken(0.00, kStart);
  EXPECT_TRUE(gate.mayTake(kStart));  // the spacing is known from the second frame on
  gate.taken(0.05, kStart);
  ASSERT_TRUE(gate.nextDue().has_value());
  EXPECT_EQ(*gate.nextDue(), kStart + milliseconds(200));
  EXPECT_FALSE(gate.mayTake(kStart + milliseconds(199)));
  EXPECT_TRUE(gate.mayTake(kStart + milliseconds(200)));
  gate.taken(0.10, kStart + milliseconds(200));
  EXPECT_EQ(*gate.nextDue(), kStart + milliseconds(300));
  // 2x: a spacing of 25 ms
  gate.setSpeed(2.0);
  gate.taken(0.15, kStart + milliseconds(300));
  EXPECT_EQ(*gate.nextDue(), kStart + milliseconds(325));
}

TEST(FrameGate, AViewerFarBehindStartsItsScheduleAfresh) {
  FrameGate gate;
  gate.setSpeed(1.0);
  gate.taken(0.00, kStart);
  gate.taken(0.05, kStart + milliseconds(50));
  // a slow render: the next frame is taken 2 s late; no rush of frames to catch up
  gate.taken(0.10, kStart + milliseconds(2050));
  EXPECT_EQ(*gate.nextDue(), kStart + milliseconds(2100));
}

TEST(FrameGate, ABadSpeedIsRefusedByName) {
  FrameGate gate;
  try {
    gate.setSpeed(-1.0);
    FAIL() << "a negative factor was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "the speed factor must be a finite number >= 0 (0: as sent)");
  }
  EXPECT_THROW(gate.setSpeed(std::numeric_limits<double>::infinity()), std::invalid_argument);
  EXPECT_EQ(gate.speed(), 0.0);
}

TEST(TimeReadout, TimeAndRealTimeFactorFromKnownFrames) {
  TimeReadout r;
  EXPECT_EQ(r.text(false), "");
  r.frame(0.0, kStart);
  EXPECT_EQ(r.text(false), "t = 0.000 s");
  r.frame(0.05, kStart + milliseconds(100));
  EXPECT_EQ(r.text(false), "t = 0.050 s  0.50\u00d7 real time");
  for (int k = 2; k <= 40; ++k) r.frame(0.05 * k, kStart + milliseconds(50 * k + 50));
  // the last second of wall time: 20 frames of 0.05 s in 1 s
  EXPECT_EQ(r.text(false), "t = 2.000 s  1.00\u00d7 real time");
  EXPECT_EQ(r.text(true), "t = 2.000 s  paused");
  r.restart();
  EXPECT_FALSE(r.time().has_value());
  EXPECT_EQ(r.text(false), "");
}

TEST(TimeReadout, ADecimalCommaLocaleChangesNothing) {
  test_support::CommaLocale comma;
  ASSERT_TRUE(comma.active()) << "no decimal-comma locale could be made";
  TimeReadout r;
  r.frame(1.5, kStart);
  r.frame(1.75, kStart + milliseconds(100));
  EXPECT_EQ(r.text(false), "t = 1.750 s  2.50\u00d7 real time");
}

}  // namespace
}  // namespace bondsim::viewer
