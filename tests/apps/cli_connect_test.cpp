// bondsim-cli --connect against a real viewer process (the ipc tests' fake viewer)
#include <signal.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "bondsim/ipc/channel_name.h"
#include "run_process.h"
#include "test_files.h"

namespace {

using namespace bondsim::testing;

const std::string kModel =
    std::string(BONDSIM_SOURCE_DIR) + "/tests/apps/data/connected_circle.bgm";
const std::string kOut = std::string(BONDSIM_BINARY_DIR) + "/test-output";

// a channel name of its own per test, so parallel tests never meet
std::string channelFor(const std::string& test) {
  return "clitest-" + test + "-" + std::to_string(getpid());
}

struct Viewer {
  int pid;
  std::string log;
};

Viewer startViewer(const std::string& channel) {
  std::filesystem::create_directories(kOut);
  const std::string log = kOut + "/" + channel + ".log";
  const std::string status = kOut + "/" + channel + ".status";
  std::filesystem::remove(status);
  const int pid = startProcess(LINK_VIEWER, {channel, "1", status}, log);
  return {pid, status};
}

TEST(CliConnect, FastRunSendsEveryFrameAndHoldsTheRepliesOneFrameLate) {
  const std::string channel = channelFor("fast");
  const Viewer viewer = startViewer(channel);
  const std::string csv = kOut + "/" + channel + ".csv";
  const auto r = runProcess(BONDSIM_CLI, {"run", kModel, "--connect", channel, "--fps", "20",
                                          "--pace", "fast", "--out", csv});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(waitProcessFor(viewer.pid, 30), 0);
  EXPECT_NE(r.output.find("41 frames sent, 41 replies, 0 skipped"), std::string::npos) << r.output;
  EXPECT_NE(readText(viewer.log).find("closed the session after 41 frames"), std::string::npos)
      << readText(viewer.log);

  // columns: time, Pipe.x, Pipe.y, Pipe.theta, Back.tx, Back.ty, Back.tt
  const auto t = readCsvRows(csv);
  ASSERT_EQ(t.size(), 41u);
  EXPECT_EQ(t[0][4], 0.0);  // nothing has come back yet
  for (size_t k = 1; k < t.size(); ++k) {
    // the fake viewer's tool probe is (x, y, 0) of the frame it answers: the previous row's
    EXPECT_EQ(t[k][4], t[k - 1][1]) << k;
    EXPECT_EQ(t[k][5], t[k - 1][2]) << k;
    // the reply's time stamp is the frame time k / fps; the solver's grid is k * h, which
    // can differ from it in the last bit
    EXPECT_NEAR(t[k][6], t[k - 1][0], 1e-12) << k;
  }
}

// realtime: each frame's reply is waited for, so the row after it lags it by one frame, never
// two; the CSV's last column says so row by row (nan before the first reply)
TEST(CliConnect, RealtimeRowsLagTheirRepliesByOneFrameAndTheCsvSaysSo) {
  const std::string channel = channelFor("delay");
  const Viewer viewer = startViewer(channel);
  const std::string csv = kOut + "/" + channel + ".csv";
  const auto r =
      runProcess(BONDSIM_CLI, {"run", kModel, "--connect", channel, "--fps", "20", "--pace",
                               "realtime", "--viewer-timeout", "30", "--out", csv});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(waitProcessFor(viewer.pid, 30), 0);
  EXPECT_NE(r.output.find("41 frames sent, 41 replies, 0 skipped"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("bondsim-cli: probe reply delay in frames: mean 1, max 1 (40 rows; "
                          "column Pipe.delay_frames)"),
            std::string::npos)
      << r.output;
  const auto cells = readCsvCells(csv);
  ASSERT_EQ(cells.size(), 42u);
  ASSERT_EQ(cells[0].size(), 8u);
  EXPECT_EQ(cells[0][7], "Pipe.delay_frames");
  EXPECT_EQ(cells[1][7], "nan");
  for (size_t k = 2; k < cells.size(); ++k) {
    EXPECT_EQ(cells[k][7], "1") << k;
    // the time stamp it is measured from: the frame before this row
    EXPECT_NEAR(std::stod(cells[k][6]), std::stod(cells[k - 1][0]), 1e-12) << k;
  }
}

// rows between frames hold the reply of the frame before them: half a frame at 0.025 s
TEST(CliConnect, RowsBetweenFramesLagTheirRepliesLess) {
  const std::string channel = channelFor("between");
  const Viewer viewer = startViewer(channel);
  const std::string csv = kOut + "/" + channel + ".csv";
  const auto r = runProcess(
      BONDSIM_CLI, {"run", kModel, "--connect", channel, "--fps", "20", "--pace", "realtime",
                    "--output-interval", "0.025", "--viewer-timeout", "30", "--out", csv});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(waitProcessFor(viewer.pid, 30), 0);
  EXPECT_NE(r.output.find("probe reply delay in frames: mean 0.75, max 1 (80 rows; column "
                          "Pipe.delay_frames)"),
            std::string::npos)
      << r.output;
  const auto cells = readCsvCells(csv);
  ASSERT_EQ(cells.size(), 82u);
  EXPECT_EQ(cells[1][7], "nan");
  for (size_t k = 2; k < cells.size(); ++k) {
    const double delay = std::stod(cells[k][7]);
    EXPECT_NEAR(delay, k % 2 == 0 ? 0.5 : 1.0, 1e-9) << k;  // row k - 1 is at (k - 1) / 40 s
  }
}

TEST(CliConnect, UnknownJointIsRefusedOnBothSides) {
  const std::string channel = channelFor("misnamed");
  const std::string model = kOut + "/" + channel + ".bgm";
  std::string source = readText(kModel);
  source.replace(source.find("base/y base/theta"), 6, "base/q");
  std::ofstream(model) << source;
  const Viewer viewer = startViewer(channel);
  const auto r = runProcess(BONDSIM_CLI, {"run", model, "--connect", channel, "--pace", "fast"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("the viewer refused the model"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("base/q"), std::string::npos) << r.output;
  EXPECT_EQ(waitProcessFor(viewer.pid, 30), 0);
  EXPECT_NE(readText(viewer.log).find("base/q"), std::string::npos) << readText(viewer.log);
}

// kill -9 of the viewer in mid-run, with both policies. The kill waits for an event (the
// viewer's status log says it is connected), never for a guess at start-up time, and nothing
// is asserted about wall-clock time: a loaded machine may take seconds to connect.
void killViewerMidRun(const std::string& policy, int expectedExit) {
  const std::string channel = channelFor("kill-" + policy);
  const Viewer viewer = startViewer(channel);
  const std::string csv = kOut + "/" + channel + ".csv";
  std::filesystem::remove(csv);
  // "stop" runs long enough that the kill surely comes before the end; "continue" runs on
  const std::string tEnd = policy == "continue" ? "3" : "60";
  std::thread killer([&] {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (readText(viewer.log).find("connected to model") == std::string::npos &&
           std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(700));  // a few frames in
    kill(viewer.pid, SIGKILL);
  });
  const auto r =
      runProcess(BONDSIM_CLI, {"run", kModel, "--connect", channel, "--pace", "realtime", "--t-end",
                               tEnd, "--on-viewer-lost", policy, "--out", csv});
  killer.join();
  waitProcessFor(viewer.pid, 30);
  EXPECT_TRUE(bondsim::ipc::removeStaleChannel(channel));  // the killed viewer left its queues
  EXPECT_EQ(r.exitCode, expectedExit) << r.output;
  EXPECT_NE(r.output.find("viewer lost"), std::string::npos) << r.output;
  // the CSV is written either way
  const auto t = readCsvRows(csv);
  ASSERT_FALSE(t.empty());
  if (policy == "continue") {
    EXPECT_EQ(t.back()[0], 3.0);
  } else {
    // realtime pacing: the run stopped when the viewer was lost, long before its end
    EXPECT_LT(t.back()[0], 60.0);
  }
}

TEST(CliConnect, KilledViewerStopsTheRunAndTheCsvIsKept) {
  killViewerMidRun("stop", 1);
}

TEST(CliConnect, KilledViewerIsSurvivedWhenAskedToContinue) {
  killViewerMidRun("continue", 0);
}

TEST(CliConnect, NoViewerIsAClearError) {
  const auto r = runProcess(BONDSIM_CLI, {"run", kModel, "--connect", channelFor("none"), "--pace",
                                          "fast", "--connect-timeout", "0.5", "--quiet"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("bondsim-cli: "), std::string::npos) << r.output;
}

}  // namespace
