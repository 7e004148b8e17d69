// a live parameter changed while bondsim-cli drives a real bondsim3d --serve at 20 FPS in
// realtime: the circle's radius steps from 1 to 2, and the viewer's probe on the moving frame
// shows the new radius within 2 frames of the change (frame indices, not timings)
#include <unistd.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "csv_table.h"
#include "run_process.h"
#include "test_files.h"

namespace {

using namespace bondsim::testing;

const std::string kData = std::string(BONDSIM_SOURCE_DIR) + "/tests/apps/data/";
const std::string kOut = std::string(BONDSIM_BINARY_DIR) + "/test-output";

// the connected circle with a radius parameter r and the real scene's probe paths
const std::string kCircle = kData + "connected_circle_radius.bgm";

TEST(Bondsim3dLiveParameter, ARadiusChangedInARealtimeRunShowsWithinTwoFrames) {
  const std::string name = "live-" + std::to_string(getpid());
  const int viewer = startProcess(BONDSIM3D,
                                  {"--serve", name, "--sessions", "1", "--size", "320x240",
                                   kData + "pipe_scene/Robots/base.xml"},
                                  kOut + "/" + name + ".log");
  const std::string csv = kOut + "/" + name + ".csv";
  std::filesystem::remove(csv);
  const auto r =
      runProcess(BONDSIM_CLI, {"run", kCircle, "--connect", name, "--pace", "realtime", "--fps",
                               "20", "--viewer-timeout", "60", "--change", "1:r=2", "--out", csv});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  ASSERT_EQ(waitProcessFor(viewer, 60), 0) << readText(kOut + "/" + name + ".log");
  EXPECT_NE(r.output.find("20 FPS, realtime pacing"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("at t = 1 s: r = 2 (was 1)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("41 frames sent, 41 replies"), std::string::npos) << r.output;

  // one row per frame: time, Pipe.x, Pipe.y, Pipe.theta, Back.tx, Back.ty, Back.tt, live.r
  const Table t = readCsvTable(csv);
  const auto& time = t["time"];
  ASSERT_EQ(time.size(), 41u);
  std::size_t change = time.size();
  for (std::size_t k = 0; k < time.size(); ++k) {
    if (std::abs(time[k] - 1.0) < 1e-9) change = k;
  }
  ASSERT_EQ(change, 20u);
  // the first frame the viewer showed with the new radius, by the frame time its reply carries,
  // and the row at which that reply came back
  std::size_t shownFrame = time.size(), replyRow = time.size();
  for (std::size_t k = 0; k < time.size(); ++k) {
    // what the model sent: radius 1 up to the change's row, 2 after it
    const double sent = std::hypot(t["Pipe.x"][k], t["Pipe.y"][k]);
    EXPECT_NEAR(sent, k <= change ? 1.0 : 2.0, 1e-9) << "frame " << k;
    EXPECT_EQ(t["live.r"][k], k <= change ? 1.0 : 2.0) << "frame " << k;
    // what the viewer's scene showed in the frame a reply answers
    const double stamp = t["Back.tt"][k];
    const auto frame = static_cast<std::size_t>(std::lround(stamp * 20.0));
    const double shown = std::hypot(t["Back.tx"][k], t["Back.ty"][k]);
    if (k == 0 || shown == 0.0) continue;  // nothing back yet
    EXPECT_NEAR(shown, frame <= change ? 1.0 : 2.0, 1e-9) << "reply in row " << k;
    if (replyRow == time.size() && shown > 1.5) {
      replyRow = k;
      shownFrame = frame;
    }
  }
  ASSERT_LT(replyRow, time.size()) << "the viewer never showed the new radius";
  // the frame after the change's row already shows it
  EXPECT_LE(shownFrame - change, 2u)
      << "the picture responded " << shownFrame - change << " frames after the change";
  EXPECT_EQ(shownFrame, change + 1);
  // and its reply is back within realtime pacing's reply lag (at most two frames today, issue 17
  // item 5)
  EXPECT_LE(replyRow - shownFrame, 2u) << "row " << replyRow;
}

}  // namespace
