// a probe trace coloured by a scalar, and its colour bar, on real offscreen pixels
#include <gtest/gtest.h>
#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <cmath>
#include <set>
#include <tuple>

#include "bondsim/render/colour_bar.h"
#include "bondsim/render/colour_scale.h"
#include "bondsim/render/offscreen_renderer.h"
#include "bondsim/render/probe_trace.h"

namespace bondsim::render {
namespace {

Rgb eightBit(const std::array<double, 3>& c) {
  return Rgb{static_cast<unsigned char>(std::lround(c[0] * 255)),
             static_cast<unsigned char>(std::lround(c[1] * 255)),
             static_cast<unsigned char>(std::lround(c[2] * 255))};
}

// a straight trace along x from value 0 (left) to 1 (right), seen from above, with its bar
struct ColouredScene {
  OffscreenRenderer off{320, 240};
  ProbeTrace trace{TraceStyle{.rgb = {0.0, 0.0, 0.0}, .lineWidth = 6.0, .lift = 0.0}};
  ColourBar bar;
  explicit ColouredScene(const ColourScale& scale) {
    off.renderer()->SetBackground(1.0, 1.0, 1.0);
    trace.setColourScale(scale);
    trace.addTo(off.renderer());
    bar.setScale(scale);
    bar.setViewHeight(240);
    bar.setVisible(true);
    bar.addTo(off.renderer());
    for (int k = 0; k <= 40; ++k) trace.addPoint({-1.0 + k / 20.0, 0.0, 0.0}, k / 40.0);
    const auto [lo, hi] = trace.colourRange();
    bar.setRange(lo, hi);
    vtkCamera* camera = off.renderer()->GetActiveCamera();
    camera->SetFocalPoint(0.0, 0.0, 0.0);
    camera->SetPosition(0.0, 0.0, 5.0);
    camera->SetViewUp(0.0, 1.0, 0.0);
    camera->SetViewAngle(30.0);
    off.renderer()->ResetCameraClippingRange();
  }
};

TEST(ColourScale, RunsFromDarkBlueToOrangeAndClamps) {
  EXPECT_EQ(colourAt(0.0), colourAt(-3.0));
  EXPECT_EQ(colourAt(1.0), colourAt(7.0));
  EXPECT_GT(colourAt(0.0)[2], colourAt(0.0)[0]);  // blue at the low end
  EXPECT_GT(colourAt(1.0)[0], colourAt(1.0)[2]);  // orange at the high end
  EXPECT_EQ(colourTitle("Pipe.err", "m"), "Pipe.err (m)");
  EXPECT_EQ(colourTitle("Pipe.err", ""), "Pipe.err");
  EXPECT_EQ(tickText(0.025), "0.025");
  EXPECT_EQ(tickText(1.98e-06), "1.98e-06");
  EXPECT_EQ(tickText(0.0), "0");
  EXPECT_EQ(tickValues(0.0, 1.0, 5), (std::vector<double>{0.0, 0.25, 0.5, 0.75, 1.0}));
}

TEST(ColourTrace, AnAutomaticRangeFollowsTheValuesSeen) {
  ProbeTrace trace;
  trace.setColourScale(ColourScale{"e (m)", 0.0, 0.0});
  trace.addPoint({0, 0, 0}, 0.5);
  EXPECT_EQ(trace.colourRange(), (std::pair<double, double>{0.5, 0.5}));
  trace.addPoint({1, 0, 0}, 0.2);
  trace.addPoint({2, 0, 0}, 0.9);
  EXPECT_EQ(trace.colourRange(), (std::pair<double, double>{0.2, 0.9}));
  EXPECT_EQ(trace.values(), (std::vector<double>{0.5, 0.2, 0.9}));
  trace.setColourScale(ColourScale{"e (m)", 0.0, 2.0});
  EXPECT_EQ(trace.colourRange(), (std::pair<double, double>{0.0, 2.0}));
  trace.setColourScale(std::nullopt);
  EXPECT_TRUE(trace.values().empty());
  EXPECT_EQ(trace.size(), 3u);
}

TEST(ColourTrace, TheLineHasTheMapsColoursAndTheBarIsDrawn) {
  ColouredScene scene(ColourScale{"Pipe.err (m)", 0.0, 0.0});
  const RgbImage image = scene.off.render();
  // the line's colours: many distinct ones, dark blue at its left end, orange at its right
  std::set<std::tuple<int, int, int>> colours;
  const int row = 120;
  int left = -1;
  int right = -1;
  for (int x = 0; x < 280; ++x) {
    const Rgb c = image.pixel(x, row);
    if (channelDistance(c, Rgb{255, 255, 255}) < 30) continue;
    colours.insert({c.r / 16, c.g / 16, c.b / 16});
    if (left < 0) left = x;
    right = x;
  }
  ASSERT_GE(left, 0) << "no line on row " << row;
  EXPECT_GT(colours.size(), 5u) << "the line should run through the colour map";
  EXPECT_LT(channelDistance(image.pixel(left + 2, row), eightBit(colourAt(0.0))), 40);
  EXPECT_LT(channelDistance(image.pixel(right - 2, row), eightBit(colourAt(1.0))), 40);
  // the bar at the right edge: the low colour at its bottom, the high one at its top
  const double* box = ColourBar::kBox;
  const int bx = static_cast<int>((box[0] + box[2]) / 2 * 320);
  const int bottom = static_cast<int>((1.0 - box[1]) * 240) - 3;
  const int top = static_cast<int>((1.0 - box[3]) * 240) + 3;
  EXPECT_LT(channelDistance(image.pixel(bx, bottom), eightBit(colourAt(0.0))), 30);
  EXPECT_LT(channelDistance(image.pixel(bx, top), eightBit(colourAt(1.0))), 30);
  // its labels and title, written without the locale
  EXPECT_EQ(scene.bar.labels(), (std::vector<std::string>{"0", "0.25", "0.5", "0.75", "1"}));
  EXPECT_EQ(scene.bar.title(), "Pipe.err (m)");
  // dark text left of the bar (the tick labels)
  int dark = 0;
  for (int y = top; y < bottom; ++y) {
    for (int x = bx - 60; x < bx - 8; ++x) dark += image.pixel(x, y).r < 100 ? 1 : 0;
  }
  EXPECT_GT(dark, 20) << "no tick labels beside the bar";

  // hidden, the bar leaves the background
  scene.bar.setVisible(false);
  const RgbImage hidden = scene.off.render();
  EXPECT_LT(channelDistance(hidden.pixel(bx, bottom), Rgb{255, 255, 255}), 5);
}

TEST(ColourTrace, AFixedRangeClampsValuesBeyondIt) {
  // 0..0.5 on a trace whose values reach 1: its right half is all the high colour
  ColouredScene scene(ColourScale{"e", 0.0, 0.5});
  const RgbImage image = scene.off.render();
  EXPECT_LT(channelDistance(image.pixel(240, 120), eightBit(colourAt(1.0))), 40);
  EXPECT_EQ(scene.bar.labels(), (std::vector<std::string>{"0", "0.125", "0.25", "0.375", "0.5"}));
}

}  // namespace
}  // namespace bondsim::render
