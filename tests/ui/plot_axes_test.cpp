// one y axis per unit: the grouping of curves and the axis titles
#include "bondsim/ui/plot_axes.h"

#include <gtest/gtest.h>

namespace bondsim::ui {
namespace {

PlotSeries curve(const std::string& name, const std::string& unit) {
  PlotSeries s;
  s.name = name;
  s.unit = unit;
  return s;
}

TEST(PlotAxes, CurvesOfDifferentUnitsNeverShareAnAxis) {
  PlotData plot;
  plot.series = {curve("Xc", "m"),         curve("phi", "rad"), curve("Yc", "m"),
                 curve("omega1", "rad/s"), curve("s", ""),      curve("k", "")};
  const AxisGroups g = groupByUnit(plot);
  EXPECT_EQ(g.units, (std::vector<std::string>{"m", "rad", "rad/s", ""}));
  EXPECT_EQ(g.axisOf, (std::vector<int>{0, 1, 0, 2, 3, 3}));
  EXPECT_EQ(axisTitle(plot, g, 0), "Xc, Yc [m]");
  EXPECT_EQ(axisTitle(plot, g, 2), "omega1 [rad/s]");
  EXPECT_EQ(axisTitle(plot, g, 3), "s, k (unit unknown)");
  EXPECT_EQ(axisTitle(plot, g, 4), "");
}

TEST(PlotAxes, WithoutUnitsTheQuantityGroups) {
  PlotData plot;
  plot.series = {curve("omega1", ""), curve("Xc", ""), curve("omega2", ""), curve("F", "")};
  plot.series[0].quantity = plot.series[2].quantity = "flow";
  plot.series[3].quantity = "effort";
  const AxisGroups g = groupByUnit(plot);
  EXPECT_EQ(g.axisOf, (std::vector<int>{0, 1, 0, 2}));
  EXPECT_EQ(axisTitle(plot, g, 0), "omega1, omega2 (flow)");
  EXPECT_EQ(axisTitle(plot, g, 1), "Xc (unit unknown)");
  EXPECT_EQ(axisTitle(plot, g, 2), "F (effort)");
  // a known unit wins over the quantity
  plot.series[2].unit = "rad/s";
  EXPECT_EQ(groupByUnit(plot).axisOf, (std::vector<int>{0, 1, 2, 3}));
}

TEST(PlotAxes, OneAxisOfUnknownUnitKeepsTheLabel) {
  PlotData plot;
  plot.yLabel = "voltage [V]";
  plot.series = {curve("a", ""), curve("b", "")};
  const AxisGroups g = groupByUnit(plot);
  ASSERT_EQ(g.units.size(), 1u);
  EXPECT_EQ(axisTitle(plot, g, 0), "voltage [V]");
  // no curves: still one axis
  plot.series.clear();
  EXPECT_EQ(groupByUnit(plot).units.size(), 1u);
}

TEST(PlotAxes, LongGroupsAreCutAndPathsKeepOneAxis) {
  PlotData plot;
  for (const char* n : {"a", "b", "c", "d"}) plot.series.push_back(curve(n, "N"));
  EXPECT_EQ(axisTitle(plot, groupByUnit(plot), 0), "a, b, ... [N]");
  plot.equalAspect = true;
  plot.series.push_back(curve("e", "m"));
  const AxisGroups g = groupByUnit(plot);
  EXPECT_EQ(g.units.size(), 1u);
  EXPECT_EQ(g.axisOf, (std::vector<int>(5, 0)));
}

}  // namespace
}  // namespace bondsim::ui
