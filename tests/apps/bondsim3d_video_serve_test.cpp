// bondsim3d --serve --record with the overlays of File > Start Video: --time-stamp, --trace PROBE
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "bondsim/render/rgb_image.h"
#include "run_process.h"
#include "test_files.h"
#include "video_probe.h"

namespace {

using namespace bondsim::testing;
namespace vt = bondsim::render::testing;

const std::string kScene =
    std::string(BONDSIM_SOURCE_DIR) + "/tests/render/data/Robots/TraceCart.xml";
const std::string kOut = std::string(BONDSIM_BINARY_DIR) + "/test-output/video-serve";

// the circle model driving the cart and asking for its centre probe
std::string model(const std::string& name) {
  std::string source =
      readText(std::string(BONDSIM_SOURCE_DIR) + "/tests/apps/data/connected_circle.bgm");
  source.replace(source.find("tool.x tool.y time"), 18,
                 "TraceCart/center.x TraceCart/center.y time");
  source.replace(source.find("base/x base/y base/theta"), 24,
                 "TraceCart/x TraceCart/y TraceCart/theta");
  std::filesystem::create_directories(kOut);
  const std::string file = kOut + "/" + name + ".bgm";
  std::ofstream(file) << source;
  return file;
}

int redPixels(const bondsim::render::RgbImage& image) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const auto c = image.pixel(x, y);
      n += (c.r > 150 && c.g < 90 && c.b < 90) ? 1 : 0;
    }
  }
  return n;
}

TEST(Bondsim3dVideoServe, RecordsTheTimeStampAndTheProbesPath) {
  const std::string name = "vserve-" + std::to_string(getpid());
  const std::string mp4 = kOut + "/" + name + ".mp4";
  const std::string log = kOut + "/" + name + ".log";
  std::filesystem::create_directories(kOut);
  const int viewer =
      startProcess(BONDSIM3D,
                   {"--serve", name, "--sessions", "1", "--record", mp4, "--size", "320x240",
                    "--time-stamp", "--trace", "TraceCart/center", kScene},
                   log);
  const auto r = runProcess(BONDSIM_CLI, {"run", model(name), "--connect", name, "--pace", "fast",
                                          "--viewer-timeout", "60", "--quiet"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  ASSERT_EQ(waitProcessFor(viewer, 60), 0) << readText(log);
  const auto probe = vt::probeVideo(mp4);
  ASSERT_TRUE(probe.readable) << probe.output;
  EXPECT_EQ(probe.codec, "h264");
  EXPECT_EQ(probe.frames, 41);
  const auto last = vt::decodeFrame(mp4, 40);
  const auto first = vt::decodeFrame(mp4, 0);
  EXPECT_GT(redPixels(last), 150);  // the path from t = 0 to 2 s
  EXPECT_LT(redPixels(first), 10);  // one point: no path yet
  // the time stamp's black box, top left
  EXPECT_LT(last.pixel(5, 5).r, 30);
  EXPECT_LT(last.pixel(5, 5).g, 30);
}

TEST(Bondsim3dVideoServe, AProbeTheSceneLacksIsAnError) {
  const auto r = runProcess(BONDSIM3D, {"--serve", "vserve-none", "--record", kOut + "/none.mp4",
                                        "--trace", "TraceCart/tail", kScene});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("--trace: " + kScene + " has no probe 'TraceCart/tail'"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(kOut + "/none.mp4"));
}

}  // namespace
