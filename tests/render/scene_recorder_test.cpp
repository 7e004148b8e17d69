// SceneRecorder: a scene's own offscreen actors at the video size, overlays, one frame per pose
#include "bondsim/render/scene_recorder.h"

#include <gtest/gtest.h>
#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "bondsim/render/camera_view.h"
#include "bondsim/render/video_overlay.h"
#include "bondsim/scene/kinematics.h"
#include "bondsim/scene/scene_loader.h"
#include "video_probe.h"

namespace bondsim::render {
namespace {

const std::filesystem::path kCart =
    std::filesystem::path(BONDSIM_SOURCE_DIR) / "tests/render/data/Robots/TraceCart.xml";

// the cart at angle a on the unit circle, facing along it
void moveCart(scene::Kinematics& kin, double a) {
  kin.setJointValues({{"TraceCart/x", 0.8 * std::cos(a)},
                      {"TraceCart/y", 0.8 * std::sin(a)},
                      {"TraceCart/theta", a}});
  kin.update();
}

// overlays with the default trace style
RecordingOverlays overlays(bool timeStamp, int traceProbe) {
  RecordingOverlays o;
  o.timeStamp = timeStamp;
  o.traceProbe = traceProbe;
  return o;
}

// pixels that are clearly the trace's red
int redPixels(const RgbImage& image) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const Rgb c = image.pixel(x, y);
      if (c.r > 150 && c.g < 90 && c.b < 90) ++n;
    }
  }
  return n;
}

TEST(SceneRecorder, RecordsOneFramePerPoseThatMatchesItsScreenshot) {
  const auto scene = scene::loadScene(kCart);
  scene::Kinematics kin(scene);
  const auto file = testing::testFolder() / "cart.mp4";
  SceneRecorder recorder(scene, kin, 320, 240, overlays(true, 0));
  recorder.setBackground({0.93, 0.94, 0.96});
  applyCameraView(recorder.renderer(), CameraView::Top);
  recorder.open(file, 20, VideoSettings{.crf = 18});
  for (int k = 0; k < 30; ++k) {
    moveCart(kin, 0.2 * k);
    recorder.record(kin, k / 20.0);
  }
  EXPECT_EQ(recorder.trace().size(), 30u);
  // a screenshot of the last state, as the recorder renders it
  const RgbImage screenshot = recorder.render(29 / 20.0);
  recorder.video().close();

  const auto probe = testing::probeVideo(file);
  ASSERT_TRUE(probe.readable) << probe.output;
  EXPECT_EQ(probe.codec, "h264");
  EXPECT_EQ(probe.width, 320);
  EXPECT_EQ(probe.height, 240);
  EXPECT_EQ(probe.frames, 30);
  EXPECT_NEAR(probe.duration, 30.0 / 20.0, 1.0 / 20.0);
  const auto diff = testing::compareImages(testing::decodeFrame(file, 29), screenshot);
  std::printf("last frame vs screenshot: mean |difference| r %.2f g %.2f b %.2f\n", diff.red,
              diff.green, diff.blue);
  EXPECT_LT(diff.worst(), 6.0);
  EXPECT_GT(redPixels(screenshot), 200) << "the cart's path is drawn";
}

TEST(SceneRecorder, OverlaysCanBeSwitchedOff) {
  const auto scene = scene::loadScene(kCart);
  scene::Kinematics kin(scene);
  SceneRecorder with(scene, kin, 320, 240, overlays(true, 1));
  SceneRecorder without(scene, kin, 320, 240, overlays(false, -1));
  for (SceneRecorder* r : {&with, &without}) {
    r->setBackground({0.93, 0.94, 0.96});
    applyCameraView(r->renderer(), CameraView::Top);
  }
  for (int k = 0; k < 20; ++k) {
    moveCart(kin, 0.25 * k);
    with.pose(kin);
    without.pose(kin);
  }
  EXPECT_EQ(with.trace().size(), 20u);
  EXPECT_EQ(without.trace().size(), 0u);
  EXPECT_FALSE(without.trace().isVisible());
  const RgbImage a = with.render(1.25);
  const RgbImage b = without.render(1.25);
  // the time stamp's black box sits in the top-left corner only when it is on
  const int scale = timeStampScale(240);
  EXPECT_EQ(scale, 2);
  const int x = 2 * scale + 1, y = 2 * scale + 1;
  EXPECT_LT(channelDistance(a.pixel(x - scale, y - scale), Rgb{0, 0, 0}), 1);
  EXPECT_GT(channelDistance(b.pixel(x - scale, y - scale), Rgb{0, 0, 0}), 100);
  // the trace's red is there only when it is on
  EXPECT_GT(redPixels(a), 200);
  EXPECT_EQ(redPixels(b), 0);
  // elsewhere the two frames are the same scene
  EXPECT_EQ(a.pixel(160, 230), b.pixel(160, 230));
}

TEST(SceneRecorder, TheCameraIsTakenFromTheLiveView) {
  const auto scene = scene::loadScene(kCart);
  scene::Kinematics kin(scene);
  SceneRecorder recorder(scene, kin, 160, 120);
  vtkNew<vtkCamera> live;
  live->SetPosition(3.0, -2.0, 1.5);
  live->SetFocalPoint(0.1, 0.2, 0.0);
  live->SetViewUp(0.0, 0.0, 1.0);
  live->SetViewAngle(40.0);
  recorder.copyCamera(live);
  vtkCamera* own = recorder.renderer()->GetActiveCamera();
  EXPECT_NE(own, live.Get());
  EXPECT_DOUBLE_EQ(own->GetPosition()[0], 3.0);
  EXPECT_DOUBLE_EQ(own->GetFocalPoint()[1], 0.2);
  EXPECT_DOUBLE_EQ(own->GetViewAngle(), 40.0);
}

TEST(SceneRecorder, AProbeTheSceneLacksIsRefused) {
  const auto scene = scene::loadScene(kCart);
  const scene::Kinematics kin(scene);
  try {
    SceneRecorder recorder(scene, kin, 160, 120, overlays(true, 2));
    FAIL() << "probe 2 of 2 was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("probe 2 cannot be traced, the scene has 2 probes"),
              std::string::npos)
        << e.what();
  }
}

TEST(SceneRecorder, RecordsAFrameRenderedElsewhereWithItsTimeStamp) {
  const auto scene = scene::loadScene(kCart);
  scene::Kinematics kin(scene);
  const auto file = testing::testFolder() / "rendered_elsewhere.mp4";
  SceneRecorder recorder(scene, kin, 320, 240, overlays(true, 0));
  recorder.open(file, 20, VideoSettings{.crf = 18});
  // a plain grey picture stands in for the live view's frame
  RgbImage grey(320, 240);
  for (auto& byte : grey.bytes()) byte = 128;
  for (int k = 0; k < 5; ++k) {
    moveCart(kin, 0.2 * k);
    recorder.recordRendered(kin, grey, k / 20.0);
  }
  // the recorder's own copy follows (trace points), so record() can take over
  EXPECT_EQ(recorder.trace().size(), 5u);
  EXPECT_EQ(recorder.video().framesWritten(), 5);
  recorder.video().close();
  const auto probe = testing::probeVideo(file);
  ASSERT_TRUE(probe.readable) << probe.output;
  EXPECT_EQ(probe.frames, 5);
  EXPECT_EQ(probe.width, 320);
  const RgbImage last = testing::decodeFrame(file, 4);
  // the time stamp's black box top-left, the given picture elsewhere, no trace drawn into it
  EXPECT_LT(channelDistance(last.pixel(3, 3), Rgb{0, 0, 0}), 20);
  EXPECT_LT(channelDistance(last.pixel(160, 200), Rgb{128, 128, 128}), 6);
  EXPECT_EQ(redPixels(last), 0);
}

TEST(SceneRecorder, AFrameOfAnotherSizeIsRefused) {
  const auto scene = scene::loadScene(kCart);
  const scene::Kinematics kin(scene);
  SceneRecorder recorder(scene, kin, 160, 120);
  try {
    recorder.recordRendered(kin, RgbImage(200, 100), 0.0);
    FAIL() << "a 200x100 frame was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("a 200x100 frame cannot go into a 160x120 video"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace bondsim::render
