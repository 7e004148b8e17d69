#include "bondsim/ui/plot_image.h"
#include "bondsim/ui/plot_style.h"

#include <gtest/gtest.h>

#include <QGuiApplication>
#include <cmath>
#include <filesystem>

namespace bondsim::ui {
namespace {

// the offscreen platform needs no display
class PlotImageTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    qputenv("QT_QPA_PLATFORM", "offscreen");
    static int argc = 1;
    static char name[] = "plot_image_test";
    static char* argv[] = {name, nullptr};
    static QGuiApplication app(argc, argv);
  }
};

TEST_F(PlotImageTest, NiceTicksUseOneTwoFiveSteps) {
  EXPECT_EQ(niceTicks(0.0, 10.0, 5), (std::vector<double>{0, 2, 4, 6, 8, 10}));
  const auto t = niceTicks(-0.3, 0.7, 5);
  ASSERT_EQ(t.size(), 5u);  // -0.2 0 0.2 0.4 0.6
  EXPECT_NEAR(t.front(), -0.2, 1e-12);
  EXPECT_NEAR(t[1] - t[0], 0.2, 1e-12);
  EXPECT_TRUE(niceTicks(1.0, 1.0, 5).empty());
}

TEST_F(PlotImageTest, CurveIsDrawnInItsColour) {
  PlotData plot;
  plot.title = "a horizontal line";
  PlotSeries s{"y = 1", {0.0, 1.0}, {1.0, 1.0}};
  PlotSeries lower{"y = 0", {0.0, 1.0}, {0.0, 0.0}};
  plot.series = {lower, s};
  const QImage image = drawPlot(plot, 400, 300);
  ASSERT_EQ(image.width(), 400);
  // the first series is blue, the second red; look for each hue along the middle column (a
  // line between pixel rows is antialiased: lighter, of the same hue)
  bool blue = false, red = false;
  for (int y = 0; y < 300; ++y) {
    const QColor c = image.pixelColor(200, y);
    if (c.hsvSaturation() < 100) continue;
    if (c.hsvHue() > 195 && c.hsvHue() < 215) blue = true;
    if (c.hsvHue() < 10 || c.hsvHue() > 350) red = true;
  }
  EXPECT_TRUE(blue);
  EXPECT_TRUE(red);
  EXPECT_EQ(image.pixelColor(2, 2), QColor(Qt::white));
}

TEST_F(PlotImageTest, TickLabelsHaveShortExponentsAndNoMinusZero) {
  EXPECT_EQ(tickLabel(5e-7, 5e-7, 2e-6), "5e-7");
  EXPECT_EQ(tickLabel(-1.5e-6, 5e-7, 2e-6), "-1.5e-6");
  EXPECT_EQ(tickLabel(-1e-22, 5e-7, 2e-6), "0");
  EXPECT_EQ(tickLabel(2e5, 1e5, 5e5), "2e5");
  EXPECT_EQ(tickLabel(0.25, 0.05, 1.0), "0.25");
  EXPECT_EQ(tickLabel(40, 10, 50), "40");
}

// the legend gets rows of its own under the x label, wrapped at the image's width, and the
// curves keep room inside the frame
TEST_F(PlotImageTest, TheLegendNeverOverlapsTheAxisLabelOrTheImageEdge) {
  PlotData plot;
  plot.xLabel = "time [s]";
  for (const char* name : {"Xc - Xref [m]", "Yc - Yref [m]", "phi - phiref [rad]",
                           "a rather long fourth name [unit]", "and a fifth one [m/s]"}) {
    plot.series.push_back({name, {0.0, 50.0}, {-2e-6, 8e-7}});
  }
  const QImage probe(1, 1, QImage::Format_RGB32);
  const QFontMetrics fm(QFont(), &probe);
  for (const int width : {1000, 400}) {
    const PlotLayout layout = plotLayout(plot, width, 600, fm);
    ASSERT_EQ(layout.legend.size(), plot.series.size());
    EXPECT_GE(layout.xLabel.top(), layout.area.bottom() + fm.height());  // under the tick labels
    for (std::size_t i = 0; i < layout.legend.size(); ++i) {
      const QRectF& box = layout.legend[i];
      EXPECT_FALSE(box.intersects(layout.xLabel)) << i << " at width " << width;
      EXPECT_FALSE(box.intersects(layout.area)) << i;
      EXPECT_LE(box.bottom(), 600.0) << i;
      for (std::size_t k = 0; k < i; ++k) EXPECT_FALSE(box.intersects(layout.legend[k])) << i << k;
      EXPECT_TRUE(box.right() <= width || box.left() == layout.legend.front().left()) << i;
    }
    if (width == 400) {
      EXPECT_GT(layout.legend.back().top(), layout.legend.front().top());
    }
  }
  // the extremes of a curve stay off the frame: no curve pixel on the frame's top or bottom row
  plot.series.resize(1);
  const QImage image = drawPlot(plot, 1000, 600);
  const QRectF area = plotLayout(plot, 1000, 600, QFontMetrics(QFont(), &image)).area;
  const auto isBlue = [](QColor c) {
    return c.hsvSaturation() > 60 && c.hsvHue() > 195 && c.hsvHue() < 215;
  };
  for (int x = static_cast<int>(area.left()) + 2; x < static_cast<int>(area.right()) - 2; ++x) {
    EXPECT_FALSE(isBlue(image.pixelColor(x, static_cast<int>(area.top()) + 1))) << x;
    EXPECT_FALSE(isBlue(image.pixelColor(x, static_cast<int>(area.bottom()) - 1))) << x;
  }
}

TEST_F(PlotImageTest, SaveWritesAPngAndRejectsTinySizes) {
  PlotData plot;
  plot.series = {{"sin", {}, {}}};
  for (int i = 0; i <= 100; ++i) {
    plot.series[0].x.push_back(i * 0.1);
    plot.series[0].y.push_back(std::sin(i * 0.1));
  }
  const auto file = std::filesystem::path(BONDSIM_BINARY_DIR) / "plot_image_test.png";
  std::filesystem::remove(file);
  savePlotPng(plot, 320, 200, QString::fromStdString(file.string()));
  EXPECT_TRUE(std::filesystem::exists(file));
  QImage back(QString::fromStdString(file.string()));
  EXPECT_EQ(back.size(), QSize(320, 200));
  EXPECT_THROW(savePlotPng(plot, 10, 10, "x.png"), std::runtime_error);
}

}  // namespace
}  // namespace bondsim::ui
