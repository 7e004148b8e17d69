// bondsim3d --serve headless, driven by bondsim-cli --connect: two real processes, real
// rendering, a real MP4
#include <signal.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "run_process.h"
#include "test_files.h"

namespace {

using namespace bondsim::testing;

const std::string kData = std::string(BONDSIM_SOURCE_DIR) + "/tests/apps/data/";
const std::string kScene = kData + "pipe_scene/Robots/base.xml";
const std::string kOut = std::string(BONDSIM_BINARY_DIR) + "/test-output";

// the circle model with the real scene's probe paths
std::string model(const std::string& name, const std::string& joints) {
  std::string source = readText(kData + "connected_circle.bgm");
  source.replace(source.find("tool.x tool.y time"), 18, "base/tool.x base/tool.y time");
  source.replace(source.find("base/x base/y base/theta"), 24, joints);
  std::filesystem::create_directories(kOut);
  const std::string file = kOut + "/" + name + ".bgm";
  std::ofstream(file) << source;
  return file;
}

std::string channel(const std::string& test) {
  return "serve-" + test + "-" + std::to_string(getpid());
}

TEST(Bondsim3dServe, EveryFrameIsRenderedRecordedAndAnsweredWithTheProbe) {
  const std::string name = channel("fast");
  const std::string mp4 = kOut + "/" + name + ".mp4";
  std::filesystem::remove(mp4);
  const int viewer = startProcess(
      BONDSIM3D, {"--serve", name, "--sessions", "1", "--record", mp4, "--size", "320x240", kScene},
      kOut + "/" + name + ".log");
  const std::string csv = kOut + "/" + name + ".csv";
  const auto r =
      runProcess(BONDSIM_CLI, {"run", model(name, "base/x base/y base/theta"), "--connect", name,
                               "--pace", "fast", "--viewer-timeout", "60", "--out", csv});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  ASSERT_EQ(waitProcessFor(viewer, 30), 0) << readText(kOut + "/" + name + ".log");
  const std::string log = readText(kOut + "/" + name + ".log");
  EXPECT_NE(log.find("served 41 frames"), std::string::npos) << log;
  EXPECT_NE(r.output.find("41 frames sent, 41 replies"), std::string::npos) << r.output;

  // the probe sits on the moving frame's origin: it returns the x, y the model sent one frame ago
  const auto t = readCsvRows(csv);
  ASSERT_EQ(t.size(), 41u);
  for (size_t k = 1; k < t.size(); ++k) {
    EXPECT_NEAR(t[k][4], t[k - 1][1], 1e-12) << k;
    EXPECT_NEAR(t[k][5], t[k - 1][2], 1e-12) << k;
    EXPECT_NEAR(t[k][6], t[k - 1][0], 1e-12) << k;
  }

  // the video holds every frame received
  const auto probe =
      runProcess("/usr/bin/ffprobe",
                 {"-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                  "stream=codec_name,width,height,nb_read_frames", "-of", "compact", mp4});
  ASSERT_EQ(probe.exitCode, 0) << probe.output;
  EXPECT_NE(probe.output.find("codec_name=h264"), std::string::npos) << probe.output;
  EXPECT_NE(probe.output.find("width=320|height=240"), std::string::npos) << probe.output;
  EXPECT_NE(probe.output.find("nb_read_frames=41"), std::string::npos) << probe.output;
}

TEST(Bondsim3dServe, AMisnamedJointIsAnErrorOnBothSides) {
  const std::string name = channel("misnamed");
  const int viewer = startProcess(BONDSIM3D, {"--serve", name, "--sessions", "1", kScene},
                                  kOut + "/" + name + ".log");
  const auto r = runProcess(BONDSIM_CLI, {"run", model(name, "base/x base/why base/theta"),
                                          "--connect", name, "--pace", "fast"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("base/why"), std::string::npos) << r.output;
  EXPECT_EQ(waitProcessFor(viewer, 30), 0);
  EXPECT_NE(readText(kOut + "/" + name + ".log").find("base/why"), std::string::npos);
}

TEST(Bondsim3dServe, AKilledSimulatorLeavesTheViewerReadyForTheNext) {
  const std::string name = channel("killsim");
  const int viewer = startProcess(BONDSIM3D, {"--serve", name, "--sessions", "2", kScene},
                                  kOut + "/" + name + ".log");
  const std::string file = model(name, "base/x base/y base/theta");
  // a realtime run of 5 s, killed once it is connected and has run a little
  const std::string log = kOut + "/" + name + ".log";
  const int sim = startProcess(
      BONDSIM_CLI, {"run", file, "--connect", name, "--pace", "realtime", "--t-end", "5"},
      kOut + "/" + name + ".sim1.log");
  auto waitFor = [&](const std::string& word) {
    for (int i = 0; i < 1000 && readText(log).find(word) == std::string::npos; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return readText(log).find(word) != std::string::npos;
  };
  if (!waitFor("connected")) {
    kill(sim, SIGKILL);
    kill(viewer, SIGKILL);
    waitProcess(sim);
    waitProcess(viewer);
    FAIL() << "the first simulator never connected: " << readText(log);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  kill(sim, SIGKILL);
  EXPECT_EQ(waitProcess(sim), 128 + SIGKILL);
  // the viewer notices the dead simulator and goes idle
  EXPECT_TRUE(waitFor("idle")) << readText(log);
  // the next simulator completes its session
  const auto r = runProcess(BONDSIM_CLI, {"run", file, "--connect", name, "--pace", "fast",
                                          "--viewer-timeout", "60", "--quiet"});
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(waitProcessFor(viewer, 30), 0);
  EXPECT_NE(readText(log).find("closed the session after 41 frames"), std::string::npos)
      << readText(log);
}

TEST(Bondsim3dServe, ASecondServerOnTheSameChannelIsRefusedNamingTheFirst) {
  const std::string name = channel("twice");
  const std::string log = kOut + "/" + name + ".log";
  const int first = startProcess(BONDSIM3D, {"--serve", name, "--sessions", "1", kScene}, log);
  for (int i = 0; i < 1500 && readText(log).find("serving") == std::string::npos; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_NE(readText(log).find("serving"), std::string::npos) << readText(log);
  const auto second = runProcess(BONDSIM3D, {"--serve", name, "--sessions", "1", kScene});
  EXPECT_EQ(second.exitCode, 1) << second.output;
  EXPECT_NE(second.output.find("bondsim3d: channel '" + name + "' is already served by pid " +
                               std::to_string(first) + " (bondsim3d)"),
            std::string::npos)
      << second.output;
  // the first still serves: a simulator completes its session with it
  const auto r =
      runProcess(BONDSIM_CLI, {"run", model(name, "base/x base/y base/theta"), "--connect", name,
                               "--pace", "fast", "--viewer-timeout", "60", "--quiet"});
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(waitProcessFor(first, 30), 0) << readText(log);
}

// the flagship: the Robotino model drives the Robotino project for 10 s at 20 FPS, and the viewer's
// centre probe comes back as the model's ipc outputs
TEST(Bondsim3dServe, RobotinoCentreProbeFollowsTheModel) {
  const std::string name = channel("robotino");
  const std::string project =
      std::string(BONDSIM_SOURCE_DIR) + "/models/robotino/Projects/Robotino.xml";
  const std::string bgm = std::string(BONDSIM_SOURCE_DIR) + "/models/robotino/robotino.bgm";
  const int viewer =
      startProcess(BONDSIM3D, {"--serve", name, "--sessions", "1", "--size", "320x240", project},
                   kOut + "/" + name + ".log");
  const std::string csv = kOut + "/" + name + ".csv";
  const auto r = runProcess(
      BONDSIM_CLI, {"run", bgm, "--t-end", "10", "--output-interval", "0.05", "--connect", name,
                    "--fps", "20", "--pace", "fast", "--viewer-timeout", "60", "--out", csv});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(waitProcessFor(viewer, 60), 0) << readText(kOut + "/" + name + ".log");
  // frames at k / 20 for k = 0..200
  EXPECT_NE(r.output.find("201 frames sent, 201 replies, 0 skipped"), std::string::npos)
      << r.output;

  // find the columns by name
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  std::vector<std::string> names;
  std::stringstream hs(header);
  for (std::string c; std::getline(hs, c, ',');) names.push_back(c);
  auto column = [&](const std::string& n) {
    return static_cast<size_t>(std::find(names.begin(), names.end(), n) - names.begin());
  };
  const size_t X = column("Pipe.X"), Y = column("Pipe.Y"), cx = column("Viewer.cx"),
               cy = column("Viewer.cy"), ct = column("Viewer.ct"), xc = column("Xc");
  ASSERT_LT(ct, names.size());
  const auto t = readCsvRows(csv);
  ASSERT_EQ(t.size(), 201u);
  for (size_t k = 1; k < t.size(); ++k) {
    // the reply held at row k answers frame k - 1: same time stamp, same position
    EXPECT_NEAR(t[k][ct], t[k - 1][0], 1e-12) << k;
    EXPECT_NEAR(t[k][cx], t[k - 1][X], 1e-9) << k;
    EXPECT_NEAR(t[k][cy], t[k - 1][Y], 1e-9) << k;
    EXPECT_EQ(t[k - 1][X], t[k - 1][xc]) << k;  // the joint sent is the model's Xc
  }
}

}  // namespace
