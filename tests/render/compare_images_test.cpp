// compare_images: tolerance, allowed fraction, the diff image and its exit codes
#include <gtest/gtest.h>

#include <filesystem>

#include "bondsim/render/rgb_image.h"
#include "run_process.h"

namespace bondsim::render {
namespace {

using bondsim::testing::runProcess;

const std::filesystem::path kOut =
    std::filesystem::path(BONDSIM_BINARY_DIR) / "test-output" / "compare_images";

// each test writes its own files: ctest runs them in parallel
std::string testName() {
  return ::testing::UnitTest::GetInstance()->current_test_info()->name();
}

// a 100x100 grey image with `changed` pixels of row 0 brightened by `delta`
std::string image(const std::string& name, int changed, int delta) {
  std::filesystem::create_directories(kOut);
  RgbImage img(100, 100);
  for (int y = 0; y < 100; ++y) {
    for (int x = 0; x < 100; ++x) img.setPixel(x, y, {100, 100, 100});
  }
  for (int x = 0; x < changed; ++x) {
    const auto v = static_cast<std::uint8_t>(100 + delta);
    img.setPixel(x, 0, {v, 100, 100});
  }
  const auto file = kOut / name;
  writePng(img, file);
  return file.string();
}

TEST(CompareImages, SmallChannelDifferencesAreTolerated) {
  const auto base = image(testName() + "_base.png", 0, 0);
  const auto r =
      runProcess(COMPARE_IMAGES, {base, image("near.png", 100, 8), (kOut / "d1.png").string()});
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_FALSE(std::filesystem::exists(kOut / "d1.png"));
}

TEST(CompareImages, AFewDifferingPixelsAreAllowedUpToTheFraction) {
  const auto base = image(testName() + "_base.png", 0, 0);
  // 40 of 10000 pixels = 0.4 % <= 0.5 %
  const auto r =
      runProcess(COMPARE_IMAGES, {base, image("few.png", 40, 80), (kOut / "d2.png").string()});
  EXPECT_EQ(r.exitCode, 0) << r.output;
  const auto strict = runProcess(
      COMPARE_IMAGES,
      {base, (kOut / "few.png").string(), (kOut / "d3.png").string(), "--max-fraction", "0.001"});
  EXPECT_EQ(strict.exitCode, 1) << strict.output;
}

TEST(CompareImages, AMismatchWritesTheDiffAndPrintsThePaths) {
  const auto base = image(testName() + "_base.png", 0, 0);
  const auto actual = image("far.png", 100, 80);
  const auto diff = (kOut / "d4.png").string();
  std::filesystem::remove(diff);
  const auto r = runProcess(COMPARE_IMAGES, {base, actual, diff});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("100 pixels differ"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("actual:   " + actual), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("diff:     " + diff), std::string::npos) << r.output;
  const RgbImage d = readPng(diff);
  EXPECT_EQ(d.pixel(5, 0), (Rgb{255, 0, 0}));
  EXPECT_NE(d.pixel(5, 5), (Rgb{255, 0, 0}));
}

TEST(CompareImages, SizeMismatchAndBadInputAreReported) {
  const auto base = image(testName() + "_base.png", 0, 0);
  std::filesystem::create_directories(kOut);
  writePng(RgbImage(50, 100), kOut / "small.png");
  const auto r =
      runProcess(COMPARE_IMAGES, {base, (kOut / "small.png").string(), (kOut / "d5.png").string()});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("size 50x100 differs from the baseline's 100x100"), std::string::npos)
      << r.output;
  const auto missing = runProcess(COMPARE_IMAGES, {base, (kOut / "none.png").string(), "d.png"});
  EXPECT_EQ(missing.exitCode, 2);
  EXPECT_NE(missing.output.find("none.png"), std::string::npos) << missing.output;
  EXPECT_EQ(runProcess(COMPARE_IMAGES, {base}).exitCode, 2);
  EXPECT_EQ(runProcess(COMPARE_IMAGES, {base, base, "d.png", "--max-fraction", "x"}).exitCode, 2);
}

}  // namespace
}  // namespace bondsim::render
