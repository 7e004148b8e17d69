// the probe trace: a polyline of past positions that is drawn but never fits the camera
#include "bondsim/render/probe_trace.h"

#include <gtest/gtest.h>
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderer.h>

#include <cmath>
#include <numbers>

#include "bondsim/render/offscreen_renderer.h"
#include "bondsim/render/primitive_actors.h"

namespace bondsim::render {
namespace {

vtkPolyData* lineData(const ProbeTrace& trace) {
  return vtkPolyData::SafeDownCast(trace.actor()->GetMapper()->GetInput());
}

TEST(ProbeTrace, EachNewPointAddsOneSegmentAndRepeatsAreSkipped) {
  ProbeTrace trace;
  EXPECT_EQ(trace.size(), 0u);
  trace.addPoint({0.0, 0.0, 0.0});
  trace.addPoint({0.0, 0.0, 0.0});  // the probe did not move
  trace.addPoint({1.0, 0.0, 0.0});
  trace.addPoint({1.0, 1.0, 0.0});
  ASSERT_EQ(trace.size(), 3u);
  EXPECT_EQ(trace.points()[2], (std::array<double, 3>{1.0, 1.0, 0.0}));
  EXPECT_EQ(lineData(trace)->GetNumberOfPoints(), 3);
  EXPECT_EQ(lineData(trace)->GetNumberOfLines(), 2);
  // drawn lifted along z, kept as given
  double p[3];
  lineData(trace)->GetPoint(1, p);
  EXPECT_NEAR(p[2], trace.style().lift, 1e-7);  // vtk keeps floats
  trace.clear();
  EXPECT_EQ(trace.size(), 0u);
  EXPECT_EQ(lineData(trace)->GetNumberOfLines(), 0);
  trace.setPoints({{0, 0, 0}, {0, 2, 0}, {2, 2, 0}, {2, 2, 0}});
  EXPECT_EQ(trace.size(), 3u);
  EXPECT_EQ(lineData(trace)->GetNumberOfLines(), 2);
}

TEST(ProbeTrace, IsUnlitAndLeftOutOfTheCameraFit) {
  ProbeTrace trace(TraceStyle{.rgb = {0.0, 1.0, 0.0}, .lineWidth = 4.0, .lift = 0.0});
  EXPECT_FALSE(trace.actor()->GetUseBounds());
  EXPECT_TRUE(trace.isVisible());
  trace.setVisible(false);
  EXPECT_FALSE(trace.isVisible());
  EXPECT_EQ(trace.style().lineWidth, 4.0);
}

// a circle traced on a grey floor, seen from above: red on the circle, floor elsewhere
TEST(ProbeTrace, TheDrawnPathShowsWhereTheProbeWent) {
  OffscreenRenderer off(240, 240);
  off.renderer()->SetBackground(1.0, 1.0, 1.0);
  auto floor = makeCuboidActor({3.0, 3.0, 0.02}, Appearance{.rgb = {0.5, 0.5, 0.5}});
  floor->SetPosition(0.0, 0.0, -0.01);
  off.renderer()->AddActor(floor);
  ProbeTrace trace;
  trace.addTo(off.renderer());
  for (int k = 0; k <= 64; ++k) {
    const double a = 2.0 * std::numbers::pi * k / 64.0;
    trace.addPoint({std::cos(a), std::sin(a), 0.0});
  }
  vtkCamera* camera = off.renderer()->GetActiveCamera();
  camera->SetPosition(0.0, 0.0, 6.0);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  off.renderer()->ResetCamera();  // fits the floor: the trace has no say
  const RgbImage image = off.render();

  // (1, 0) in the world is right of the centre, at the circle's radius in pixels
  int reddest = 0;
  for (int x = 120; x < 240; ++x) {
    const Rgb c = image.pixel(x, 120);
    if (c.r > 150 && c.g < 80 && c.b < 80) reddest = x;
  }
  EXPECT_GT(reddest, 150) << "no red line right of the centre";
  const Rgb centre = image.pixel(120, 120);
  EXPECT_LT(channelDistance(centre, Rgb{128, 128, 128}), 60) << "the centre is floor";

  // hidden: no red anywhere
  trace.setVisible(false);
  const RgbImage hidden = off.render();
  int red = 0;
  for (int y = 0; y < 240; ++y) {
    for (int x = 0; x < 240; ++x) {
      const Rgb c = hidden.pixel(x, y);
      if (c.r > 150 && c.g < 80 && c.b < 80) ++red;
    }
  }
  EXPECT_EQ(red, 0);
}

}  // namespace
}  // namespace bondsim::render
