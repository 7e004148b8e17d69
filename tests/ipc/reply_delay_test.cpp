// coupling::RowReply and the feedback rule: the delay of a held reply in frames, and a realtime
// run at 20 FPS against a real `bondsim3d --serve` in which every row after the first reply lags
// it by at most one frame (checked by frame indices; no wall-clock assertion)
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "bondsim/bondgraph/model_io.h"
#include "bondsim/coupling/reply_delay.h"
#include "bondsim/coupling/viewer_coupling.h"
#include "bondsim/dae/simulation.h"
#include "run_process.h"
#include "test_files.h"

namespace {

using namespace bondsim;

TEST(ReplyDelay, IsCountedInFramesFromTheReplysTimeStamp) {
  EXPECT_EQ(coupling::delayInFrames(0.15, 0.1, 20), 1.0);  // not 1.0000000000000009
  EXPECT_EQ(coupling::delayInFrames(0.3, 0.1, 20), 4.0);
  EXPECT_EQ(coupling::delayInFrames(1.0 / 3.0, 0.0, 30), 10.0);
  EXPECT_DOUBLE_EQ(coupling::delayInFrames(0.125, 0.1, 20), 0.5);  // a row between frames
  EXPECT_TRUE(std::isnan(coupling::delayInFrames(0.1, std::nan(""), 20)));
}

TEST(ReplyDelay, StatsCountOnlyRowsThatHoldAReply) {
  coupling::ReplyDelayStats stats;
  EXPECT_EQ(stats.meanFrames(), 0.0);
  stats.add({0.0, std::nan(""), std::nan(""), {}});
  stats.add({0.05, 0.0, 1.0, {}});
  stats.add({0.075, 0.05, 0.5, {}});
  stats.add({0.1, 0.0, 2.0, {}});
  EXPECT_EQ(stats.rows(), 3u);
  EXPECT_DOUBLE_EQ(stats.meanFrames(), 3.5 / 3);
  EXPECT_EQ(stats.maxFrames(), 2.0);
}

// the circle model with the real scene's probe paths (the tool probe on the moving frame)
bondgraph::Model circle() {
  std::string text = bondsim::testing::readText(std::string(BONDSIM_SOURCE_DIR) +
                                                "/tests/apps/data/connected_circle.bgm");
  const std::string from = "tool.x tool.y time";
  text.replace(text.find(from), from.size(), "base/tool.x base/tool.y time");
  return bondgraph::readModelString(text, "circle.bgm");
}

bool queuesLeft(const std::string& channel) {
  for (const auto& e : std::filesystem::directory_iterator("/dev/shm")) {
    if (e.path().filename().string().find(channel) != std::string::npos) return true;
  }
  return false;
}

TEST(ReplyDelay, RealtimeAgainstTheViewerLagsAtMostOneFrame) {
  const std::string channel = "delay-rt-" + std::to_string(getpid());
  const std::string out = std::string(BONDSIM_BINARY_DIR) + "/test-output";
  std::filesystem::create_directories(out);
  const int viewer = bondsim::testing::startProcess(
      BONDSIM3D,
      {"--serve", channel, "--sessions", "1", "--size", "320x240",
       std::string(BONDSIM_SOURCE_DIR) + "/tests/apps/data/pipe_scene/Robots/base.xml"},
      out + "/" + channel + ".log");
  const auto model = circle();
  const auto compiled = dae::compileModel(model);
  coupling::CouplingOptions o;
  o.channel = channel;
  o.pacing.fps = 20;
  o.pacing.mode = ipc::PacingMode::Realtime;
  o.connectTimeout = std::chrono::milliseconds(60000);
  o.viewerTimeout = std::chrono::milliseconds(30000);  // a loaded machine answers late, not never
  std::vector<coupling::RowReply> held;
  std::vector<dae::OutputRow> rows;
  ipc::PacingStats stats;
  {
    coupling::ViewerCoupling c(model, compiled, o);
    dae::SolverOptions solver = dae::solverOptionsFor(model);
    solver.outputInterval = c.solverInterval(0.025);  // a row between every two frames
    dae::simulateWithSystem(compiled, solver, [&](const dae::OutputRow& r, dae::ModelDae& s) {
      if (!c.atRow(r, s)) return false;
      held.push_back(c.rowReply());
      rows.push_back(r);
      return true;
    });
    stats = c.finish();
    EXPECT_EQ(c.delayStats().rows(), 80u);
    EXPECT_EQ(c.delayStats().maxFrames(), 1.0);
    EXPECT_NEAR(c.delayStats().meanFrames(), (40 * 1.0 + 40 * 0.5) / 80, 1e-9);
  }
  EXPECT_EQ(bondsim::testing::waitProcessFor(viewer, 60), 0)
      << bondsim::testing::readText(out + "/" + channel + ".log");
  EXPECT_EQ(stats.framesSent, 41u);
  EXPECT_EQ(stats.repliesReceived, 41u);
  EXPECT_FALSE(stats.viewerLost) << stats.lostReason;

  ASSERT_EQ(held.size(), 81u);
  EXPECT_TRUE(std::isnan(held[0].delayFrames));  // nothing has come back at t = 0
  const auto& names = compiled.channelNames();
  const auto col = [&](const std::string& n) {
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), n) - names.begin());
  };
  const std::size_t tx = col("Back.tx"), x = col("Pipe.x"), tt = col("Back.tt");
  ASSERT_LT(std::max({tx, x, tt}), names.size());
  for (std::size_t i = 1; i < held.size(); ++i) {
    const auto& h = held[i];
    EXPECT_EQ(h.rowTime, rows[i].time);
    // row i lies between frames (i - 1) / 2 and (i + 1) / 2; it holds the reply to the frame
    // at or just before it, which the row's own time-stamp output confirms
    const auto rowFrame = static_cast<long>((i - 1) / 2);
    EXPECT_EQ(std::lround(h.replyTime * 20), rowFrame) << i;
    EXPECT_NEAR(h.delayFrames, i % 2 == 0 ? 1.0 : 0.5, 1e-9) << i;  // row times are k h
    EXPECT_LE(h.delayFrames, 1.0) << i;
    EXPECT_EQ(rows[i].channels[tt], h.replyTime) << i;
    // and the value is the viewer's probe of that frame: the model's x of that frame's row
    EXPECT_NEAR(rows[i].channels[tx], rows[2 * rowFrame].channels[x], 1e-12) << i;
  }
  EXPECT_FALSE(queuesLeft(channel));
}

}  // namespace
