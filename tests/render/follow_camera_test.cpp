// the follow camera: where it stands, and its damped, per-frame motion
#include "bondsim/render/follow_camera.h"

#include <gtest/gtest.h>
#include <vtkCamera.h>
#include <vtkNew.h>

#include <cmath>

namespace bondsim::render {
namespace {

double distance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

TEST(FollowCamera, StandsAtTheDistanceAndElevation) {
  FollowCamera follow(FollowSettings{.distance = 2.0, .elevation = 30.0, .azimuth = -90.0});
  follow.reset({1.0, 2.0, 0.5});
  const auto p = follow.position();
  EXPECT_NEAR(distance(p, follow.focalPoint()), 2.0, 1e-12);
  EXPECT_NEAR(p[2] - 0.5, 2.0 * std::sin(30.0 * M_PI / 180.0), 1e-12);  // elevation
  EXPECT_NEAR(p[0], 1.0, 1e-12);                                        // azimuth -90: from -y
  EXPECT_LT(p[1], 2.0);
  vtkNew<vtkCamera> camera;
  follow.apply(camera);
  EXPECT_NEAR(camera->GetDistance(), 2.0, 1e-9);
  EXPECT_DOUBLE_EQ(camera->GetFocalPoint()[0], 1.0);
}

TEST(FollowCamera, TheFirstStepJumpsThenEachFrameClosesItsFraction) {
  FollowCamera follow(FollowSettings{.smoothing = 0.25});
  EXPECT_FALSE(follow.started());
  follow.step({4.0, 0.0, 0.0});
  EXPECT_EQ(follow.focalPoint(), (std::array<double, 3>{4.0, 0.0, 0.0}));
  follow.step({0.0, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(follow.focalPoint()[0], 3.0);  // a quarter of the way
  follow.step({0.0, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(follow.focalPoint()[0], 2.25);
  follow.forget();
  follow.step({-1.0, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(follow.focalPoint()[0], -1.0);
}

TEST(FollowCamera, AMovingTargetIsFollowedWithABoundedLagTheSameEveryTime) {
  // a target moving 1 cm per frame: the lag settles at (1 - a) / a frames of travel
  auto run = [] {
    FollowCamera follow(FollowSettings{.smoothing = 0.2});
    std::array<double, 3> target{0.0, 0.0, 0.0};
    double lag = 0.0;
    for (int k = 0; k < 200; ++k) {
      target[0] = 0.01 * k;
      follow.step(target);
      lag = distance(target, follow.focalPoint());
    }
    return std::pair{follow.focalPoint(), lag};
  };
  const auto [focal, lag] = run();
  EXPECT_NEAR(lag, 0.01 * 0.8 / 0.2, 1e-9);
  EXPECT_EQ(run().first, focal);  // per frame, not per wall-clock second: reproducible
}

TEST(FollowCamera, BadSettingsAreBroughtIntoRange) {
  FollowCamera follow(FollowSettings{.distance = -1.0, .elevation = 120.0, .smoothing = 0.0});
  EXPECT_EQ(follow.settings().distance, 1.0);
  EXPECT_EQ(follow.settings().elevation, 89.0);
  EXPECT_EQ(follow.settings().smoothing, 1.0);
}

}  // namespace
}  // namespace bondsim::render
