// bondsim::coupling: the frame grid, the ipc block binding, and a whole connected run against
// the fake viewer process (sample and hold of the replies, bye at the end)
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <string>

#include "bondsim/bondgraph/model_io.h"
#include "bondsim/coupling/frame_grid.h"
#include "bondsim/coupling/viewer_binding.h"
#include "bondsim/coupling/viewer_coupling.h"
#include "bondsim/dae/simulation.h"
#include "bondsim/ipc/link_error.h"
#include "run_process.h"
#include "test_files.h"

namespace {

using namespace bondsim;

const std::string kModel =
    std::string(BONDSIM_SOURCE_DIR) + "/tests/apps/data/connected_circle.bgm";

bondgraph::Model circle(const std::string& from = "", const std::string& to = "") {
  std::string text = bondsim::testing::readText(kModel);
  if (!from.empty()) text.replace(text.find(from), from.size(), to);
  return bondgraph::readModelString(text, "circle.bgm");
}

TEST(CouplingGrid, HoldsTheOutputAndTheFrameTimes) {
  EXPECT_DOUBLE_EQ(coupling::commonGrid(0.05, 20), 0.05);
  EXPECT_DOUBLE_EQ(coupling::commonGrid(0.02, 20), 0.01);
  EXPECT_DOUBLE_EQ(coupling::commonGrid(0.1, 20), 0.05);
  EXPECT_TRUE(coupling::onOutputGrid(0.3, 0.1, 2.0));
  EXPECT_FALSE(coupling::onOutputGrid(0.35, 0.1, 2.0));
  EXPECT_TRUE(coupling::onOutputGrid(1.97, 0.1, 1.97));  // the end time always
}

TEST(CouplingGrid, NoCommonGridIsAnErrorNamingBothIntervals) {
  try {
    coupling::commonGrid(std::sqrt(2.0) / 100, 20);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("and the frame interval 1/20 s have no common grid"), std::string::npos)
        << what;
  }
}

TEST(CouplingBinding, MapsJointsAndProbesOfTheIpcBlock) {
  const auto model = circle();
  const auto compiled = dae::compileModel(model);
  const auto b = coupling::bindToViewer(model, compiled);
  EXPECT_EQ(b.hello.modelName, "connected_circle");
  EXPECT_EQ(b.hello.jointNames, (std::vector<std::string>{"base/x", "base/y", "base/theta"}));
  EXPECT_EQ(b.hello.probeNames, std::vector<std::string>{"tool"});
  ASSERT_EQ(b.channels.size(), 3u);
  EXPECT_EQ(compiled.channelNames()[b.channels[2]], "Pipe.theta");
  ASSERT_EQ(b.probes.size(), 3u);
  EXPECT_EQ(b.probes[1].probe, 0);
  EXPECT_EQ(b.probes[1].coordinate, 1);
  EXPECT_EQ(b.probes[2].probe, -1);  // the time stamp
  EXPECT_EQ(b.probes[1].name, "Pipe.ty");
  EXPECT_EQ(b.probes[1].entry, "tool.y");
  EXPECT_EQ(b.probes[2].entry, "time");
  EXPECT_EQ(b.blockName, "Pipe");
}

TEST(CouplingBinding, TheTraceColourInputIsNoJoint) {
  // the circle's Pipe with a fourth input, the angle again, as its trace colour channel
  std::string text = bondsim::testing::readText(kModel);
  text.replace(text.find("<port name=\"tx\""), 0, "<port name=\"c\" kind=\"in\"/>\n      ");
  text.replace(text.find("<property name=\"probes\""), 0,
               "<property name=\"trace-colour\" value=\"c\"/>\n      <property "
               "name=\"trace-units\" value=\"rad\"/>\n      <property name=\"trace-range\" "
               "value=\"0 2\"/>\n      ");
  text.replace(text.find("<port name=\"b\""), 0, "<port name=\"c\" kind=\"out\"/>\n      ");
  text.replace(text.find("  </document>"), 0, "    <signal from=\"Split.c\" to=\"Pipe.c\"/>\n");
  const auto model = bondgraph::readModelString(text, "coloured.bgm");
  const auto compiled = dae::compileModel(model);
  const auto b = coupling::bindToViewer(model, compiled);
  EXPECT_EQ(b.hello.jointNames, (std::vector<std::string>{"base/x", "base/y", "base/theta"}));
  EXPECT_EQ(b.channels.size(), 3u);
  EXPECT_EQ(b.hello.colourName, "Pipe.c");
  EXPECT_EQ(b.hello.colourUnits, "rad");
  EXPECT_EQ(b.hello.colourMin, 0.0);
  EXPECT_EQ(b.hello.colourMax, 2.0);
  ASSERT_GE(b.colourChannel, 0);
  EXPECT_EQ(compiled.channelNames()[static_cast<std::size_t>(b.colourChannel)], "Pipe.c");
  for (std::size_t c : b.channels) EXPECT_NE(compiled.channelNames()[c], "Pipe.c");
}

TEST(CouplingBinding, ErrorsNameTheFileLineAndBlock) {
  const auto model = circle("base/x base/y base/theta", "base/x base/y");
  try {
    coupling::bindToViewer(model, dae::compileModel(model));
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "circle.bgm:24: <component name=\"Pipe\">: property 'joints' names 2 scene joints "
              "for 3 inputs");
  }
  const auto bad = circle("tool.x tool.y time", "tool.x tool.w time");
  EXPECT_THROW(
      {
        try {
          coupling::bindToViewer(bad, dae::compileModel(bad));
        } catch (const std::runtime_error& e) {
          EXPECT_NE(std::string(e.what()).find("probes entry 'tool.w' is neither"),
                    std::string::npos);
          throw;
        }
      },
      std::runtime_error);
}

TEST(CouplingRun, NoViewerIsALinkErrorAfterTheTimeout) {
  const auto model = circle();
  const auto compiled = dae::compileModel(model);
  coupling::CouplingOptions o;
  o.channel = "coupling-none-" + std::to_string(getpid());
  o.connectTimeout = std::chrono::milliseconds(300);
  try {
    coupling::ViewerCoupling c(model, compiled, o);
    FAIL() << "expected an error";
  } catch (const ipc::LinkError& e) {
    const std::string base = "bondsim." + std::to_string(getuid()) + "." + o.channel;
    EXPECT_EQ(std::string(e.what()), "no viewer is serving channel '" + o.channel + "': queues '" +
                                         base + ".to-viewer' and '" + base +
                                         ".to-sim' did not both appear within 300 ms");
  }
}

TEST(CouplingRun, TheWaitForAViewerCanBeCancelledAndTimesOut) {
  const auto model = circle();
  const auto compiled = dae::compileModel(model);
  coupling::CouplingOptions o;
  o.channel = "coupling-cancel-" + std::to_string(getpid());
  o.connectTimeout = std::chrono::milliseconds(10000);
  int polls = 0;
  o.cancelled = [&] { return ++polls == 3; };
  const auto started = std::chrono::steady_clock::now();
  try {
    coupling::ViewerCoupling c(model, compiled, o);
    FAIL() << "expected an error";
  } catch (const coupling::ConnectCancelled& e) {
    EXPECT_EQ(std::string(e.what()),
              "stopped while waiting for a viewer on pipe '" + o.channel + "'");
  }
  EXPECT_EQ(polls, 3);
  EXPECT_LT(std::chrono::steady_clock::now() - started, std::chrono::seconds(5));
  o.cancelled = [] { return false; };
  o.connectTimeout = std::chrono::milliseconds(300);
  try {
    coupling::ViewerCoupling c(model, compiled, o);
    FAIL() << "expected an error";
  } catch (const ipc::LinkError& e) {
    EXPECT_EQ(std::string(e.what()),
              "no viewer is serving channel '" + o.channel + "' after 300 ms");
  }
}

// the fake viewer answers each frame with the tool probe at (x, y, 0) of that frame
TEST(CouplingRun, EveryFrameIsAnsweredAndHeldOneFrameLate) {
  const std::string channel = "coupling-run-" + std::to_string(getpid());
  const std::string out = std::string(BONDSIM_BINARY_DIR) + "/test-output";
  std::filesystem::create_directories(out);
  const std::string status = out + "/" + channel + ".status";
  std::filesystem::remove(status);
  const int viewer = bondsim::testing::startProcess(LINK_VIEWER_PATH, {channel, "1", status},
                                                    out + "/" + channel + ".log");
  const auto model = circle();
  const auto compiled = dae::compileModel(model);
  coupling::CouplingOptions o;
  o.channel = channel;
  o.pacing.fps = 20;
  o.pacing.mode = ipc::PacingMode::Fast;
  coupling::ViewerCoupling c(model, compiled, o);
  EXPECT_EQ(c.channel(), channel);
  dae::SolverOptions solver = dae::solverOptionsFor(model);
  solver.outputInterval = c.solverInterval(solver.outputInterval);
  std::vector<dae::OutputRow> rows;
  dae::simulateWithSystem(compiled, solver, [&](const dae::OutputRow& r, dae::ModelDae& system) {
    if (!c.atRow(r, system)) return false;
    rows.push_back(r);
    return true;
  });
  const auto stats = c.finish();
  // the reply to frame k is held from t_k on: the row at t_(k+1) lags it by one frame
  EXPECT_EQ(c.delayStats().rows(), 40u);
  EXPECT_EQ(c.delayStats().meanFrames(), 1.0);
  EXPECT_EQ(c.delayStats().maxFrames(), 1.0);
  EXPECT_EQ(c.rowReply().rowTime, 2.0);
  EXPECT_EQ(c.rowReply().replyTime, 1.95);
  EXPECT_EQ(c.rowReply().delayFrames, 1.0);
  // the held values, as the model's ipc outputs got them: the fake probe is (x, y) of t = 1.95
  ASSERT_EQ(c.rowReply().values.size(), 3u);
  EXPECT_EQ(c.rowReply().values[2], 1.95);
  EXPECT_EQ(stats.framesLate, 0u);
  EXPECT_EQ(stats.framesSent, 41u);
  EXPECT_EQ(stats.repliesReceived, 41u);
  EXPECT_EQ(c.finish().framesSent, 41u);  // a second finish changes nothing
  EXPECT_EQ(bondsim::testing::waitProcessFor(viewer, 30), 0);
  EXPECT_NE(bondsim::testing::readText(status).find("closed the session after 41 frames"),
            std::string::npos)
      << bondsim::testing::readText(status);
  // channels: Back.tx, Back.ty, Back.tt, Pipe.x, Pipe.y, Pipe.theta (the model's order)
  const auto& names = compiled.channelNames();
  const auto col = [&](const std::string& n) {
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), n) - names.begin());
  };
  const std::size_t tx = col("Back.tx"), x = col("Pipe.x"), tt = col("Back.tt");
  ASSERT_LT(std::max({tx, x, tt}), names.size());
  ASSERT_EQ(rows.size(), 41u);
  EXPECT_EQ(c.rowReply().values[0], rows[39].channels[x]);
  for (std::size_t k = 1; k < rows.size(); ++k) {
    EXPECT_EQ(rows[k].channels[tx], rows[k - 1].channels[x]) << k;
    EXPECT_NEAR(rows[k].channels[tt], rows[k - 1].time, 1e-12) << k;
  }
}

}  // namespace
