// the viewer's headless screenshot, run as a real process under a display
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "bondsim/render/rgb_image.h"
#include "run_process.h"

namespace {

using bondsim::render::channelDistance;
using bondsim::render::readPng;
using bondsim::render::Rgb;
using bondsim::testing::runProcess;

const std::filesystem::path kOut = std::filesystem::path(BONDSIM_BINARY_DIR) / "test-output";
// the viewer's background, 0.93 0.94 0.96 in 8 bits
const Rgb kBackground{237, 240, 245};

std::string out(const std::string& name) {
  std::filesystem::create_directories(kOut);
  const auto file = kOut / name;
  std::filesystem::remove(file);
  return file.string();
}

TEST(Bondsim3dScreenshot, BuiltInSampleRendersAtTheRequestedSize) {
  const std::string png = out("sample.png");
  const auto r = runProcess(BONDSIM3D, {"--screenshot", png, "--size", "400x300"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto image = readPng(png);
  EXPECT_EQ(image.width(), 400);
  EXPECT_EQ(image.height(), 300);
  EXPECT_LE(channelDistance(image.pixel(2, 2), kBackground), 2);
  // the sample's objects cover the centre
  EXPECT_GT(channelDistance(image.pixel(200, 150), kBackground), 40);
}

TEST(Bondsim3dScreenshot, FileSceneShowsItsColourAtTheCentre) {
  const std::string png = out("two_boxes_top.png");
  const auto r = runProcess(BONDSIM3D, {"--screenshot", png, "--size", "200x200", "--camera", "top",
                                        std::string(FIXTURES) + "/two_boxes.xml"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto image = readPng(png);
  const Rgb centre = image.pixel(100, 100);
  // a lit red box seen from above: red dominates, green and blue are dark
  EXPECT_GT(centre.r, 120) << int(centre.r);
  EXPECT_LT(centre.g, 30);
  EXPECT_LT(centre.b, 30);
  EXPECT_LE(channelDistance(image.pixel(1, 1), kBackground), 2);
}

TEST(Bondsim3dScreenshot, WholeWindowScreenshotHasTheWindowSize) {
  const std::string png = out("window.png");
  const auto r = runProcess(BONDSIM3D, {"--window-screenshot", png, "--size", "900x600"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto image = readPng(png);
  EXPECT_EQ(image.width(), 900);
  EXPECT_EQ(image.height(), 600);
}

// Qt's own -style and -stylesheet reach QApplication: a dark style sheet darkens the window
TEST(Bondsim3dScreenshot, QtStyleOptionsPassThroughToTheWindow) {
  const std::string qss = out("dark.qss");
  {
    std::ofstream sheet(qss);
    sheet << "QWidget { background-color: #202020; color: #e0e0e0; }\n";
  }
  const std::string png = out("window_dark.png");
  const auto r =
      runProcess(BONDSIM3D, {"-style", "Fusion", "-stylesheet", qss, "--window-screenshot", png,
                             "--size", "900x600", std::string(FIXTURES) + "/two_boxes.xml"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto image = readPng(png);
  ASSERT_EQ(image.width(), 900);
  // the bottom of the tree pane, left of the 3D view: the sheet's background
  EXPECT_LE(channelDistance(image.pixel(60, 560), Rgb{32, 32, 32}), 4);
  // without its value, -stylesheet is a command-line error, not a file name
  const auto bad = runProcess(BONDSIM3D, {"--window-screenshot", png, "-stylesheet"});
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_NE(bad.output.find("option -stylesheet needs a value"), std::string::npos) << bad.output;
}

TEST(Bondsim3dScreenshot, BadSceneNamesFileAndLineAndFails) {
  const std::string file = std::string(FIXTURES) + "/malformed_unknown_ref.xml";
  const auto r = runProcess(BONDSIM3D, {"--screenshot", out("bad.png"), file});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find(file + ":4: <render>: ref 2 does not name a body or assembly above it"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(kOut / "bad.png"));
}

TEST(Bondsim3dScreenshot, BadOptionsExitWithTwo) {
  EXPECT_EQ(runProcess(BONDSIM3D, {"--size", "12"}).exitCode, 2);
  const auto r = runProcess(BONDSIM3D, {"--camera", "side"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find("--camera expects iso, top, front, fit or follow:PATH, got 'side'"),
            std::string::npos);
  const auto zoom = runProcess(BONDSIM3D, {"--zoom", "0"});
  EXPECT_EQ(zoom.exitCode, 2);
  EXPECT_NE(zoom.output.find("--zoom expects a positive number, got '0'"), std::string::npos);
}

// the share of pixels that are not the background
double covered(const bondsim::render::RgbImage& image) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x)
      n += channelDistance(image.pixel(x, y), kBackground) > 8;
  }
  return static_cast<double>(n) / (image.width() * image.height());
}

const std::string kRobotino = BONDSIM_SOURCE_DIR "/models/robotino/Projects/Robotino.xml";

TEST(Bondsim3dScreenshot, FollowFramesTheRobotCloserThanTheIsoView) {
  const std::string iso = out("robotino-iso.png");
  const std::string follow = out("robotino-follow.png");
  const auto a = runProcess(BONDSIM3D, {"--project", kRobotino, "--set", "Robotino/X=1.5", "--size",
                                        "320x240", "--screenshot", iso});
  ASSERT_EQ(a.exitCode, 0) << a.output;
  const auto b =
      runProcess(BONDSIM3D, {"--project", kRobotino, "--set", "Robotino/X=1.5", "--size", "320x240",
                             "--camera", "follow:Robotino/center", "--follow-distance", "1",
                             "--follow-elevation", "20", "--screenshot", follow});
  ASSERT_EQ(b.exitCode, 0) << b.output;
  const auto far = readPng(iso);
  const auto near = readPng(follow);
  // the iso view fits the 6 m arena; the follow camera stands 1 m from the robot, which moved
  // 1.5 m off the arena's centre, and keeps it in the middle of the picture
  const Rgb centre = near.pixel(160, 100);
  EXPECT_GT(channelDistance(centre, far.pixel(160, 100)), 20);
  EXPECT_LT(std::abs(static_cast<int>(centre.r) - static_cast<int>(centre.b)), 30)
      << "the robot's grey parts, not the floor";
  // a robot a few dozen pixels wide in the arena view fills much of the follow view
  EXPECT_GT(covered(near), 0.9);  // the floor fills the rest, none of the background shows
}

TEST(Bondsim3dScreenshot, FitFramesTheArenaWithoutATrace) {
  const std::string fit = out("robotino-fit.png");
  const std::string iso = out("robotino-iso2.png");
  const auto a = runProcess(BONDSIM3D, {"--project", kRobotino, "--size", "320x240", "--camera",
                                        "fit", "--screenshot", fit});
  ASSERT_EQ(a.exitCode, 0) << a.output;
  const auto b = runProcess(BONDSIM3D, {"--project", kRobotino, "--size", "320x240", "--camera",
                                        "iso", "--screenshot", iso});
  ASSERT_EQ(b.exitCode, 0) << b.output;
  // no trace yet: fit is the whole arena seen as iso does
  const auto f = readPng(fit);
  const auto i = readPng(iso);
  long diff = 0;
  for (int y = 0; y < 240; ++y) {
    for (int x = 0; x < 320; ++x) diff += channelDistance(f.pixel(x, y), i.pixel(x, y)) > 10;
  }
  EXPECT_LT(diff, 50);
  EXPECT_GT(covered(f), 0.2);
}

TEST(Bondsim3dScreenshot, ABadFollowPathIsNamedWithValidOnes) {
  const std::string png = out("robotino-bad-follow.png");
  const auto r = runProcess(BONDSIM3D, {"--project", kRobotino, "--camera",
                                        "follow:Robotino/centre", "--screenshot", png});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("bondsim3d: --camera follow:Robotino/centre: " + kRobotino +
                          " has no probe or element 'Robotino/centre' (try 'Robotino/center', "),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(png));
  const auto bad = runProcess(BONDSIM3D, {"--camera", "follow:", "--screenshot", png});
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_NE(bad.output.find("--camera expects iso, top, front, fit or follow:PATH, got 'follow:'"),
            std::string::npos)
      << bad.output;
  const auto elevation = runProcess(BONDSIM3D, {"--follow-elevation", "95", "--screenshot", png});
  EXPECT_EQ(elevation.exitCode, 2);
  EXPECT_NE(elevation.output.find("--follow-elevation expects degrees from -89 to 89, got '95'"),
            std::string::npos)
      << elevation.output;
}

}  // namespace
