// the hover read-out: values between points, curves that do not cover the time, locales
#include "bondsim/ui/plot_readout.h"

#include <gtest/gtest.h>

#include <clocale>
#include <cmath>

namespace bondsim::ui {
namespace {

TEST(PlotReadout, InterpolatesBetweenPoints) {
  const PlotSeries s{"u", {0, 1, 2}, {0, 10, 30}};
  EXPECT_DOUBLE_EQ(valueAt(s, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(valueAt(s, 0.25), 2.5);
  EXPECT_DOUBLE_EQ(valueAt(s, 1.0), 10.0);
  EXPECT_DOUBLE_EQ(valueAt(s, 1.5), 20.0);
  EXPECT_DOUBLE_EQ(valueAt(s, 2.0), 30.0);
  EXPECT_TRUE(std::isnan(valueAt(s, -0.1)));
  EXPECT_TRUE(std::isnan(valueAt(s, 2.1)));
  EXPECT_TRUE(std::isnan(valueAt(PlotSeries{}, 0.0)));
  EXPECT_TRUE(std::isnan(valueAt(s, NAN)));
}

TEST(PlotReadout, NamesEachShownCurveWithItsUnit) {
  std::setlocale(LC_NUMERIC, "de_DE.UTF-8");  // a decimal comma, when installed
  PlotData plot;
  plot.xLabel = "time [s]";
  PlotSeries a{"Xc", {0, 1}, {0, 0.5}};
  a.unit = "m";
  PlotSeries b{"phi", {0, 1}, {1, 3}};
  PlotSeries late{"late", {5, 6}, {1, 1}};
  plot.series = {a, b, late};
  EXPECT_EQ(readoutText(plot, {}, 0.5).toStdString(), "time [s] = 0.5\nXc = 0.25 m\nphi = 2");
  // a hidden curve is left out
  EXPECT_EQ(readoutText(plot, {true, false, true}, 0.5).toStdString(),
            "time [s] = 0.5\nXc = 0.25 m");
  EXPECT_EQ(readoutText(plot, {}, 1.0 / 3).toStdString(),
            "time [s] = 0.3333\nXc = 0.1667 m\nphi = 1.667");
  std::setlocale(LC_NUMERIC, "C");
}

}  // namespace
}  // namespace bondsim::ui
