// bondsim3d --serve --record with the overlays of File > Start Video: --time-stamp, --trace PROBE
#include <unistd.h>

#include <gtest/gtest.h>

#include <cmath>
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

// the circle model with its angle (0 to 2 rad) as the ipc block's trace colour channel
std::string colouredModel(const std::string& name, const std::string& colourInput) {
  std::string source = readText(model(name));
  source.replace(source.find("<port name=\"b\" kind=\"out\" side=\"right\" offset=\"0.7\"/>"), 55,
                 "<port name=\"b\" kind=\"out\" side=\"right\" offset=\"0.7\"/>\n"
                 "      <port name=\"c\" kind=\"out\" side=\"right\" offset=\"0.9\"/>");
  source.replace(source.find("<port name=\"tx\""), 0,
                 "<port name=\"c\" kind=\"in\" side=\"bottom\" offset=\"0.5\"/>\n      ");
  source.replace(source.find("    </component>\n    <component name=\"Back\""), 0,
                 "      <property name=\"trace-colour\" value=\"" + colourInput +
                     "\"/>\n      <property name=\"trace-units\" value=\"rad\"/>\n");
  source.replace(source.find("  </document>"), 0, "    <signal from=\"Split.c\" to=\"Pipe.c\"/>\n");
  const std::string file = kOut + "/" + name + "-coloured.bgm";
  std::ofstream(file) << source;
  return file;
}

TEST(Bondsim3dVideoServe, FollowsTheCartAndColoursItsPathByTheChannel) {
  const std::string name = "vcolour-" + std::to_string(getpid());
  const std::string mp4 = kOut + "/" + name + ".mp4";
  const std::string log = kOut + "/" + name + ".log";
  std::filesystem::create_directories(kOut);
  const int viewer =
      startProcess(BONDSIM3D,
                   {"--serve", name, "--sessions", "1", "--record", mp4, "--size", "320x240",
                    "--trace", "TraceCart/center", "--camera", "follow:TraceCart/center",
                    "--follow-distance", "3", "--follow-elevation", "60", kScene},
                   log);
  const auto r = runProcess(BONDSIM_CLI, {"run", colouredModel(name, "c"), "--connect", name,
                                          "--pace", "fast", "--viewer-timeout", "60", "--quiet"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  ASSERT_EQ(waitProcessFor(viewer, 60), 0) << readText(log);
  const auto last = vt::decodeFrame(mp4, 40);
  // the path in the map's colours: purple where the angle was about 1 rad, orange near the cart
  // (2 rad); the follow camera shows only the last part of the circle
  int purple = 0;
  int orange = 0;
  long cartX = 0;
  long cartY = 0;
  int cart = 0;
  for (int y = 0; y < last.height(); ++y) {
    for (int x = 0; x < 260; ++x) {  // left of the colour bar and its panel
      const auto c = last.pixel(x, y);
      purple += (c.r > 90 && c.b > 110 && c.g < 70) ? 1 : 0;
      orange += (c.r > 200 && c.g > 100 && c.g < 190 && c.b < 110) ? 1 : 0;
      if (c.b > 130 && c.r < 100 && c.g > 90 && c.g < 160) {  // the steel blue cart
        cartX += x;
        cartY += y;
        ++cart;
      }
    }
  }
  EXPECT_GT(purple, 20) << "no middle value colour on the path";
  EXPECT_GT(orange, 20) << "no high value colour on the path";
  // the colour bar at the right edge: dark blue at its bottom, orange at its top
  const auto bottom = last.pixel(303, 188);
  const auto top = last.pixel(303, 52);
  EXPECT_GT(bottom.b, bottom.r) << int(bottom.r) << " " << int(bottom.g) << " " << int(bottom.b);
  EXPECT_GT(top.r, top.b) << int(top.r) << " " << int(top.g) << " " << int(top.b);
  // the follow camera keeps the cart (1 m/s on its circle) near the middle: its lag of 4
  // frames is 0.2 m at 3 m, about 30 px
  ASSERT_GT(cart, 50) << "the cart is not in the picture";
  EXPECT_LT(std::hypot(cartX / double(cart) - 160.0, cartY / double(cart) - 120.0), 50.0);
}

TEST(Bondsim3dVideoServe, AMisspeltColourChannelIsRefusedNamingIt) {
  const std::string name = "vcolour-bad-" + std::to_string(getpid());
  const auto r = runProcess(BONDSIM_CLI, {"run", colouredModel(name, "cc"), "--quiet"});
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("<property name=\"trace-colour\">: property 'trace-colour' names "
                          "'cc', which is not a scalar input of ipc block 'Pipe' (it has 'x', "
                          "'y', 'theta', 'c')"),
            std::string::npos)
      << r.output;
}

TEST(Bondsim3dVideoServe, ABadFollowPathIsAnError) {
  const auto r = runProcess(
      BONDSIM3D, {"--serve", "vserve-follow", "--camera", "follow:TraceCart/tail", kScene});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("--camera follow:TraceCart/tail: " + kScene +
                          " has no probe or element 'TraceCart/tail' (try 'TraceCart/center', "
                          "'TraceCart/nose', 'TraceCart', "),
            std::string::npos)
      << r.output;
}

}  // namespace
