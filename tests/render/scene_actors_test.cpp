// the scene renderer: one actor per render element, joint motion through user matrices only
#include "bondsim/render/scene_actors.h"

#include <gtest/gtest.h>
#include <vtkActor.h>
#include <vtkMapper.h>
#include <vtkMatrix4x4.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>

#include <cmath>
#include <numbers>

#include "bondsim/scene/kinematics.h"
#include "bondsim/scene/scene_loader.h"

namespace bondsim::render {
namespace {

const std::filesystem::path kData = std::filesystem::path(BONDSIM_SOURCE_DIR) / "tests/render/data";

// the world bounds of an actor: its mapper bounds moved by its user matrix
std::array<double, 6> bounds(vtkActor* a) {
  std::array<double, 6> b{};
  a->GetMapper()->Update();
  a->GetBounds(b.data());
  return b;
}

TEST(SceneActors, OneActorPerRenderElementWithItsColour) {
  const auto scene = scene::loadScene(kData / "Objects/AllPrimitives.xml");
  const scene::Kinematics kin(scene);
  const SceneActors actors(scene, kin);
  ASSERT_EQ(actors.actors().size(), 6u);
  EXPECT_EQ(actors.geometryBuilds(), 6);
  double rgb[3];
  actors.actors()[3].actor->GetProperty()->GetColor(rgb);
  EXPECT_NEAR(rgb[0], 1.0, 1e-9);  // gold
  EXPECT_NEAR(rgb[1], 215.0 / 255.0, 1e-3);
  // the ball (radius 0.16) sits where its assembly put it: x 0.6, z 0.16
  const auto b = bounds(actors.actors()[3].actor);
  EXPECT_NEAR((b[0] + b[1]) / 2, 0.6, 1e-3);
  EXPECT_NEAR((b[4] + b[5]) / 2, 0.16, 1e-3);
  EXPECT_NEAR(b[5] - b[4], 0.32, 1e-3);
  // the STL part is scaled from mm: 300 mm wide
  const auto w = bounds(actors.actors()[5].actor);
  EXPECT_NEAR(w[1] - w[0], 0.3, 1e-6);
}

TEST(SceneActors, JointMotionRewritesOnlyTheUserMatrix) {
  const auto scene = scene::loadScene(kData / "Robots/NestedArm.xml");
  scene::Kinematics kin(scene);
  SceneActors actors(scene, kin);
  ASSERT_EQ(actors.actors().size(), 4u);
  const SceneActor& hand = actors.actors()[3];
  vtkPolyData* geometry = vtkPolyData::SafeDownCast(hand.actor->GetMapper()->GetInput());
  vtkMatrix4x4* matrix = hand.placement;
  EXPECT_EQ(hand.actor->GetUserMatrix(), matrix);
  EXPECT_NEAR(matrix->GetElement(0, 3), 1.1, 1e-12);

  kin.setJointValue("NestedArm/Turn", std::numbers::pi / 2);
  kin.setJointValue("NestedArm/Reach", 0.2);
  kin.update();
  actors.updateTransforms(kin);
  // same objects, same geometry; the matrix holds the frame's world transform
  EXPECT_EQ(actors.geometryBuilds(), 4);
  EXPECT_EQ(hand.actor->GetUserMatrix(), matrix);
  EXPECT_EQ(vtkPolyData::SafeDownCast(hand.actor->GetMapper()->GetInput()), geometry);
  const scene::Transform& t = kin.frameWorld(static_cast<size_t>(hand.frame));
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c)
      EXPECT_EQ(matrix->GetElement(r, c), t[static_cast<size_t>(4 * r + c)]);
  }
  EXPECT_NEAR(matrix->GetElement(0, 3), 0.0, 1e-12);
  EXPECT_NEAR(matrix->GetElement(1, 3), 1.3, 1e-12);
  const auto b = bounds(hand.actor);
  EXPECT_NEAR((b[2] + b[3]) / 2, 1.3, 1e-3);
}

TEST(SceneActors, RobotinoHasAnActorForEveryVisual) {
  const auto scene = scene::loadScene(std::filesystem::path(BONDSIM_SOURCE_DIR) /
                                      "models/robotino/Projects/Robotino.xml");
  const scene::Kinematics kin(scene);
  const SceneActors actors(scene, kin);
  EXPECT_EQ(actors.actors().size(), scene.visuals.size());
  EXPECT_GT(actors.actors().size(), 10u);
  for (size_t i = 0; i < actors.actors().size(); ++i) {
    EXPECT_EQ(actors.actors()[i].label, scene.visuals[i].label);
  }
}

}  // namespace
}  // namespace bondsim::render

namespace bondsim::render {
namespace {

// an edit that changes colours only builds no geometry; a changed body builds only its visual
TEST(SceneActors, AnEditedSceneBuildsOnlyTheGeometryThatChanged) {
  const std::filesystem::path file =
      std::filesystem::path(BONDSIM_SOURCE_DIR) / "tests/render/data/Robots/NestedArm.xml";
  const auto before = scene::loadScene(file);
  const scene::Kinematics k0(before);
  const SceneActors first(before, k0);
  ASSERT_EQ(first.geometryBuilds(), 4);

  auto recoloured = scene::loadScene(file);
  recoloured.visuals[3].colour = {0.0, 1.0, 0.0};
  const scene::Kinematics k1(recoloured);
  const SceneActors second(recoloured, k1, first);
  EXPECT_EQ(second.geometryBuilds(), 0);
  ASSERT_EQ(second.actors().size(), 4u);
  double rgb[3];
  second.actors()[3].actor->GetProperty()->GetColor(rgb);
  EXPECT_EQ(rgb[1], 1.0);
  EXPECT_EQ(second.actors()[0].actor->GetMapper(), first.actors()[0].actor->GetMapper());

  // the upper arm grows: its visual alone is built again, with the new length
  auto longer = scene::loadScene(file);
  const int upper = longer.visuals[1].items.front().body;
  longer.bodies[static_cast<size_t>(upper)].size.x = 0.9;
  const scene::Kinematics k2(longer);
  const SceneActors third(longer, k2, second);
  EXPECT_EQ(third.geometryBuilds(), 1);
  EXPECT_NE(third.actors()[1].actor->GetMapper(), second.actors()[1].actor->GetMapper());
  EXPECT_EQ(third.actors()[2].actor->GetMapper(), second.actors()[2].actor->GetMapper());
  third.actors()[1].actor->GetMapper()->Update();
  double bounds[6];
  third.actors()[1].actor->GetMapper()->GetBounds(bounds);
  EXPECT_NEAR(bounds[1] - bounds[0], 0.9, 1e-6);  // VTK keeps points as float
}

}  // namespace
}  // namespace bondsim::render
