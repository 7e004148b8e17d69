// the ranges the plot's axes show: each y axis over its own shown curves, equal scales for paths
#include "bondsim/ui/plot_ranges.h"

#include <gtest/gtest.h>

#include <cmath>

namespace bondsim::ui {
namespace {

TEST(PlotRanges, EachAxisCoversItsOwnShownCurves) {
  PlotData plot;
  plot.series = {
      {"m", {0, 10}, {-0.04, 431.8}}, {"rad", {0, 5}, {0, 0.9}}, {"big", {0, 1}, {0, 1e6}}};
  const PlotRanges r = plotRanges(plot, {true, true, false}, {0, 1, 0}, 2, 500, 300);
  EXPECT_EQ(r.x, (std::pair<double, double>{0, 10}));
  ASSERT_EQ(r.y.size(), 2u);
  EXPECT_EQ(r.y[0], (std::pair<double, double>{-100, 500}));  // whole ticks of 100; "big" hidden
  EXPECT_NEAR(r.y[1].first, -0.2, 1e-12);
  EXPECT_NEAR(r.y[1].second, 1.0, 1e-12);
}

TEST(PlotRanges, EmptyFlatAndNonFiniteData) {
  PlotData plot;
  EXPECT_EQ(plotRanges(plot, {}, {}, 1, 100, 100).x, (std::pair<double, double>{0, 1}));
  plot.series = {{"flat", {2, 2}, {3, NAN}}};
  const PlotRanges r = plotRanges(plot, {}, {0}, 1, 100, 100);
  EXPECT_EQ(r.x, (std::pair<double, double>{1.5, 2.5}));
  EXPECT_LE(r.y[0].first, 2.5);
  EXPECT_GE(r.y[0].second, 3.5);
}

TEST(PlotRanges, PathsGetEqualScales) {
  PlotData plot;
  plot.equalAspect = true;
  plot.series = {{"path", {-1, 1}, {-1, 1}}};
  const PlotRanges r = plotRanges(plot, {}, {0}, 1, 400, 200);
  const double perPixelX = (r.x.second - r.x.first) / 400;
  const double perPixelY = (r.y[0].second - r.y[0].first) / 200;
  EXPECT_NEAR(perPixelX, perPixelY, 1e-12);
  EXPECT_NEAR(r.y[0].first, -1.08, 1e-12);  // 4 % of the span as room on the tighter axis
  EXPECT_NEAR(r.x.first + r.x.second, 0, 1e-12);
}

}  // namespace
}  // namespace bondsim::ui
