// the checked-in Robotino model: round trips, structure, geometry that fits together
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <tuple>

#include <gtest/gtest.h>

#include "bondsim/scene/document_validator.h"
#include "bondsim/scene/kinematics.h"
#include "bondsim/scene/scene_loader.h"
#include "bondsim/scene/xml_reader.h"
#include "bondsim/scene/xml_writer.h"
#include "test_paths.h"

namespace bondsim::scene {
namespace {

constexpr double kPi = std::numbers::pi;

std::string bytesOf(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// every well-formed scene file below `root`: the .xml files of Robots/, Objects/, Tools/ and
// Projects/ folders (other XML, such as bond-graph models, is not ours)
std::vector<std::filesystem::path> sceneFiles(const std::filesystem::path& root) {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(root)) {
    const std::string folder = e.path().parent_path().filename().string();
    const bool sceneFolder =
        folder == "Robots" || folder == "Objects" || folder == "Tools" || folder == "Projects";
    if (sceneFolder && e.path().extension() == ".xml" &&
        e.path().filename().string().rfind("malformed_", 0) != 0) {
      out.push_back(e.path());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(SceneFiles, EveryFileRoundTripsByteIdentically) {
  auto files = sceneFiles(std::filesystem::path(BONDSIM_SOURCE_DIR) / "models");
  const auto fixtures = sceneFiles(test::dataRoot());
  files.insert(files.end(), fixtures.begin(), fixtures.end());
  ASSERT_EQ(files.size(), 11u + 5u);  // models: the Robotino 6, Arm3 3, the tutorial 2
  for (const auto& file : files) {
    const Document doc = readFile(file);
    EXPECT_NO_THROW(validateDocument(doc)) << file;
    const std::string written = writeString(*doc.root);
    EXPECT_EQ(written, bytesOf(file)) << file << " is not in the writer's format";
    const Document again = readString(written, "again");
    EXPECT_TRUE(sameContent(*doc.root, *again.root)) << file;
  }
}

class Robotino : public ::testing::Test {
 protected:
  SceneInstance scene = loadScene(test::robotinoRoot() / "Projects" / "Robotino.xml");
  Kinematics kin{scene};

  // lowest world z over the vertices of every visual whose label starts with `prefix`
  double lowestZ(const std::string& prefix) const {
    double low = 1e9;
    for (std::size_t v = 0; v < scene.visuals.size(); ++v) {
      if (scene.visuals[v].label.rfind(prefix, 0) != 0) continue;
      for (std::size_t i = 0; i < scene.visuals[v].items.size(); ++i) {
        const Transform t = kin.visualItemWorld(v, i);
        const BodyNode& body =
            scene.bodies[static_cast<std::size_t>(scene.visuals[v].items[i].body)];
        for (const auto& tri : body.mesh->triangles) {
          for (const Vec3& p : tri.vertices) {
            const Vec3 s{p.x * body.scale, p.y * body.scale, p.z * body.scale};
            low = std::min(low, transformPoint(t, s).z);
          }
        }
      }
    }
    return low;
  }
};

TEST_F(Robotino, Structure) {
  EXPECT_EQ(kin.jointCount(), 3u + 3u + 18u);
  for (const char* p : {"Robotino/X", "Robotino/Y", "Robotino/Phi", "Robotino/Axle1",
                        "Robotino/Axle3", "Robotino/Axle1/Wheel_1/Roller1",
                        "Robotino/Axle2/Wheel_2/Roller6", "Robotino/Axle3/Wheel_3/Roller3"}) {
    EXPECT_NO_THROW(kin.jointIndex(p)) << p;
  }
  EXPECT_GE(scene.findFrame("Ground"), 0);
  EXPECT_GE(scene.findFrame("Robotino/Axle2/Wheel_2"), 0);
  ASSERT_EQ(scene.probes.size(), 1u);
  EXPECT_EQ(scene.probes[0].path, "Robotino/center");
  // chassis, bumper, sensors, camera, 3 supporters, 18 rollers, floor, walls
  EXPECT_EQ(scene.visuals.size(), 4u + 3u + 18u + 2u);
}

TEST_F(Robotino, CenterProbeFollowsTheVirtualJoints) {
  EXPECT_NEAR(kin.probeWorld("Robotino/center").z, 0.030, 1e-12);
  kin.setJointValues({{"Robotino/X", 1.0}, {"Robotino/Y", -2.0}, {"Robotino/Phi", 0.7}});
  kin.update();
  const Vec3 c = kin.probeWorld("Robotino/center");
  EXPECT_NEAR(c.x, 1.0, 1e-12);
  EXPECT_NEAR(c.y, -2.0, 1e-12);
  EXPECT_NEAR(c.z, 0.030, 1e-12);
  // wheel 2's axle x_2 points opposite to the robot's x (paper Figure 8)
  const Transform& axle2 = kin.frameWorld("Robotino/Axle2");
  EXPECT_NEAR(axle2[0], -std::cos(0.7), 1e-12);
  EXPECT_NEAR(axle2[4], -std::sin(0.7), 1e-12);
  const Vec3 w2 = translationOf(axle2);
  EXPECT_NEAR(std::hypot(w2.x - 1.0, w2.y + 2.0), 0.132, 1e-12);
  EXPECT_NEAR(w2.z, 0.040, 1e-12);  // wheel centre one wheel radius above the floor
}

TEST_F(Robotino, WheelsTouchTheFloorAtEveryAngle) {
  EXPECT_NEAR(lowestZ("Robotino/Phi/chassis"), 0.030, 1e-7);
  for (double deg = -180.0; deg <= 180.0; deg += 7.5) {
    for (int w = 1; w <= 3; ++w) {
      kin.setJointValue("Robotino/Axle" + std::to_string(w), deg * kPi / 180.0);
    }
    kin.update();
    for (int w = 1; w <= 3; ++w) {
      const double low =
          lowestZ("Robotino/Axle" + std::to_string(w) + "/Wheel_" + std::to_string(w) + "/Roller");
      // one roller always reaches the floor; tessellation leaves it at most 0.2 mm above
      EXPECT_GT(low, -1e-6) << "wheel " << w << " at " << deg;
      EXPECT_LT(low, 2e-4) << "wheel " << w << " at " << deg;
    }
  }
}

TEST_F(Robotino, RollerAtTheBottomForItsSector) {
  // at wheel angle -60 k deg roller k+1 is the one at the bottom
  for (int k = 0; k < 6; ++k) {
    kin.setJointValue("Robotino/Axle1", -k * kPi / 3);
    kin.update();
    const std::string roller = "Robotino/Axle1/Wheel_1/Roller" + std::to_string(k + 1);
    EXPECT_NEAR(translationOf(kin.frameWorld(roller)).z, 0.012, 1e-12) << roller;
    EXPECT_LT(lowestZ(roller), 1e-6) << roller;
  }
}

// every STL part is a closed surface: each edge is used once in each direction
TEST(RobotinoParts, ClosedAndSmall) {
  std::uintmax_t total = 0;
  int parts = 0;
  for (const auto& e : std::filesystem::directory_iterator(test::robotinoRoot() / "Parts")) {
    if (e.path().extension() != ".stl") continue;
    ++parts;
    total += std::filesystem::file_size(e.path());
    const Mesh mesh = readStl(e.path());
    EXPECT_GT(mesh.triangles.size(), 100u) << e.path();
    using Key = std::tuple<float, float, float>;
    std::map<std::pair<Key, Key>, int> edges;
    for (const auto& t : mesh.triangles) {
      for (int i = 0; i < 3; ++i) {
        const Vec3& a = t.vertices[static_cast<std::size_t>(i)];
        const Vec3& b = t.vertices[static_cast<std::size_t>((i + 1) % 3)];
        const Key ka{static_cast<float>(a.x), static_cast<float>(a.y), static_cast<float>(a.z)};
        const Key kb{static_cast<float>(b.x), static_cast<float>(b.y), static_cast<float>(b.z)};
        ++edges[{ka, kb}];
      }
    }
    int open = 0;
    for (const auto& [edge, n] : edges) {
      const auto reverse = edges.find({edge.second, edge.first});
      if (n != 1 || reverse == edges.end() || reverse->second != 1) ++open;
    }
    EXPECT_EQ(open, 0) << e.path() << " is not closed";
  }
  EXPECT_EQ(parts, 6);
  EXPECT_LT(total, 3u * 1024u * 1024u);
}

}  // namespace
}  // namespace bondsim::scene
