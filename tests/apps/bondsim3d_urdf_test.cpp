// bondsim3d --import-urdf as a process: the imported arm's probes from --print-probes against
// forward kinematics computed here from the URDF's numbers, and malformed input refused cleanly
#include <gtest/gtest.h>

#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "probes_json.h"
#include "run_process.h"
#include "test_files.h"

namespace {

namespace fs = std::filesystem;
using bondsim::testing::parseProbesJson;
using bondsim::testing::runProcess;

const fs::path kUrdf = fs::path(BONDSIM_SOURCE_DIR) / "tests" / "scene" / "data" / "urdf";

// ---- an independent forward kinematics of tests/scene/data/urdf/arm6.urdf ----

using Vec = std::array<double, 3>;
using Mat = std::array<Vec, 3>;  // rows

Mat mul(const Mat& a, const Mat& b) {
  Mat c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) c[i][j] += a[i][k] * b[k][j];
  return c;
}

Vec mul(const Mat& a, const Vec& v) {
  Vec out{};
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) out[i] += a[i][k] * v[k];
  return out;
}

Vec add(const Vec& a, const Vec& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}

// URDF rpy: roll about x, then pitch about y, then yaw about z, all about fixed axes
Mat rpy(double r, double p, double y) {
  const Mat rx{{{1, 0, 0}, {0, std::cos(r), -std::sin(r)}, {0, std::sin(r), std::cos(r)}}};
  const Mat ry{{{std::cos(p), 0, std::sin(p)}, {0, 1, 0}, {-std::sin(p), 0, std::cos(p)}}};
  const Mat rz{{{std::cos(y), -std::sin(y), 0}, {std::sin(y), std::cos(y), 0}, {0, 0, 1}}};
  return mul(rz, mul(ry, rx));
}

// Rodrigues: rotation by `q` about the direction of `axis`
Mat about(Vec axis, double q) {
  const double n = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  const double x = axis[0] / n, y = axis[1] / n, z = axis[2] / n;
  const double c = std::cos(q), s = std::sin(q), t = 1 - c;
  return {{{t * x * x + c, t * x * y - s * z, t * x * z + s * y},
           {t * x * y + s * z, t * y * y + c, t * y * z - s * x},
           {t * x * z - s * y, t * y * z + s * x, t * z * z + c}}};
}

struct UrdfJoint {
  const char* name;
  const char* parent;
  const char* child;
  Vec xyz, rpy;
  Vec axis;
  char type;  // 'r' revolute/continuous, 'p' prismatic, 'f' fixed
};

// the numbers of arm6.urdf, copied by hand
const UrdfJoint kArm[] = {
    {"j1", "base_link", "link1", {0, 0, 0.15}, {0, 0, 0.3}, {0, 0, 1}, 'r'},
    {"j2", "link1", "link2", {0.05, 0, 0.1}, {1.5707963267948966, 0.1, -0.2}, {0, 0, 1}, 'r'},
    {"j3", "link2", "link3", {0.4, 0.02, -0.01}, {-0.3, 0.25, 0.7}, {0, 0.6, 0.8}, 'r'},
    {"stage", "link3", "link4", {0.1, 0, 0.05}, {0.2, -1.1, 0.4}, {1, 0, 0}, 'p'},
    {"j4", "link4", "link5", {0, 0.3, 0}, {-1.2, 0.5, 2.9}, {0.3, -0.5, 0.81}, 'r'},
    {"j5", "link5", "link6", {0.08, -0.04, 0.12}, {0.9, 1.3, -0.6}, {0, 1, 0}, 'r'},
    {"j6", "link6", "link7", {0, 0.02, 0.06}, {-2.2, -0.7, 0.05}, {1, 1, 0}, 'r'},
    {"tool_mount", "link7", "tool", {0, 0, 0.1}, {3.0, -0.4, 1.0}, {1, 0, 0}, 'f'},
    {"camera_mount", "link2", "camera", {0.1, 0.1, 0}, {0, 0.5, 0}, {1, 0, 0}, 'f'},
};

struct Pose {
  Mat r{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  Vec p{0, 0, 0};
};

// every link's origin in the world (the base link at the origin), for joint values `q`
std::map<std::string, Vec> linkOrigins(const std::map<std::string, double>& q) {
  std::map<std::string, Pose> world{{"base_link", Pose{}}};
  for (const UrdfJoint& j : kArm) {  // parents come first in kArm
    const Pose& parent = world.at(j.parent);
    Pose joint;
    joint.r = mul(parent.r, rpy(j.rpy[0], j.rpy[1], j.rpy[2]));
    joint.p = add(parent.p, mul(parent.r, j.xyz));
    const double v = q.count(j.name) ? q.at(j.name) : 0.0;
    if (j.type == 'r') joint.r = mul(joint.r, about(j.axis, v));
    if (j.type == 'p') {
      const double n =
          std::sqrt(j.axis[0] * j.axis[0] + j.axis[1] * j.axis[1] + j.axis[2] * j.axis[2]);
      joint.p =
          add(joint.p, mul(joint.r, Vec{v * j.axis[0] / n, v * j.axis[1] / n, v * j.axis[2] / n}));
    }
    world[j.child] = joint;
  }
  std::map<std::string, Vec> out;
  for (const auto& [link, pose] : world) out[link] = pose.p;
  return out;
}

// ---- the app ----

std::string exact(double v) {
  char buffer[64];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, r.ptr);
}

// a fresh model root of this test's own
struct TempRoot : bondsim::testing::ScratchRoot {
  TempRoot()
      : ScratchRoot(std::string("bondsim3d_urdf_") +
                    ::testing::UnitTest::GetInstance()->current_test_info()->name()) {}
};

TEST(Bondsim3dUrdf, ImportedArmProbesMatchIndependentForwardKinematics) {
  TempRoot root;
  const std::string robot = (root.path / "Robots" / "Arm6.xml").string();
  const auto imported =
      runProcess(BONDSIM3D, {"--import-urdf", (kUrdf / "arm6.urdf").string(), "--save", robot});
  ASSERT_EQ(imported.exitCode, 0) << imported.output;
  EXPECT_NE(imported.output.find("10 links, 7 moving and 2 fixed joints, 0 meshes; wrote " + robot),
            std::string::npos)
      << imported.output;

  std::mt19937 random(20261217);
  std::uniform_real_distribution<double> angle(-3.0, 3.0), stroke(0.0, 0.2);
  double worst = 0.0;
  for (int trial = 0; trial < 6; ++trial) {
    std::map<std::string, double> q;
    for (const UrdfJoint& j : kArm) {
      if (j.type == 'r') q[j.name] = angle(random);
      if (j.type == 'p') q[j.name] = stroke(random);
    }
    std::vector<std::string> args{"--project", robot, "--print-probes"};
    for (const auto& [name, v] : q) {
      args.push_back("--set");
      args.push_back("Arm6/" + name + "=" + exact(v));
    }
    const auto r = runProcess(BONDSIM3D, args);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const auto probes = parseProbesJson(r.output);
    const auto expected = linkOrigins(q);
    ASSERT_EQ(probes.size(), expected.size()) << r.output;
    for (const auto& [link, p] : expected) {
      const auto found = probes.find("Arm6/" + link);
      ASSERT_NE(found, probes.end()) << link << "\n" << r.output;
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(found->second[k], p[k], 1e-12) << link << " trial " << trial << " axis " << k;
        worst = std::max(worst, std::abs(found->second[k] - p[k]));
      }
    }
  }
  std::printf("largest probe deviation from the independent kinematics: %.3g m\n", worst);
}

TEST(Bondsim3dUrdf, ImportedRobotRendersAndRoundTrips) {
  TempRoot root;
  const std::string robot = (root.path / "Robots" / "Mapping.xml").string();
  const auto imported =
      runProcess(BONDSIM3D, {"--import-urdf", (kUrdf / "mapping.urdf").string(), "--save", robot,
                             "--package-path", (kUrdf / "packages").string()});
  ASSERT_EQ(imported.exitCode, 0) << imported.output;
  EXPECT_NE(imported.output.find("3 meshes"), std::string::npos) << imported.output;
  EXPECT_TRUE(fs::is_regular_file(root.path / "Parts" / "Mapping" / "fin.stl"));
  const auto probes = runProcess(BONDSIM3D, {"--project", robot, "--print-probes"});
  ASSERT_EQ(probes.exitCode, 0) << probes.output;
  EXPECT_EQ(parseProbesJson(probes.output).size(), 5u) << probes.output;
}

struct Refused {
  const char* fixture;
  const char* text;  // a piece of the message naming the element
};

TEST(Bondsim3dUrdf, MalformedUrdfExitsWithAnErrorAndWritesNothing) {
  const Refused cases[] = {
      {"malformed_xml.urdf", ":5: XML syntax error"},
      {"malformed_loop.urdf", ":10: <link name=\"a\">: not connected to the root link"},
      {"malformed_missing_parent.urdf", ":5: <joint name=\"shoulder\">: invalid URDF"},
      {"malformed_missing_mesh.urdf", ":3: <link name=\"base\">: <mesh filename="},
      {"malformed_nan.urdf", ":5: <joint name=\"elbow\">: invalid URDF"},
      {"malformed_dae_mesh.urdf", "only STL meshes can be imported"},
      {"malformed_unknown_package.urdf", "cannot resolve 'package://no_such_package/"},
  };
  for (const Refused& c : cases) {
    TempRoot root;
    const fs::path robot = root.path / "Robots" / "Bad.xml";
    const std::string urdf = (kUrdf / c.fixture).string();
    const auto r = runProcess(BONDSIM3D, {"--import-urdf", urdf, "--save", robot.string()});
    EXPECT_EQ(r.exitCode, 1) << c.fixture << "\n" << r.output;
    EXPECT_NE(r.output.find("bondsim3d: " + urdf + ":"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(c.text), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(robot)) << c.fixture;
    EXPECT_FALSE(fs::exists(root.path / "Parts")) << c.fixture;
    EXPECT_EQ(std::distance(fs::directory_iterator(root.path / "Robots"), fs::directory_iterator{}),
              0)
        << c.fixture << ": a temporary file was left behind";
  }
}

TEST(Bondsim3dUrdf, ImportWithoutSaveIsAUsageError) {
  const auto r = runProcess(BONDSIM3D, {"--import-urdf", (kUrdf / "arm6.urdf").string()});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find("--import-urdf needs --save OUT.xml"), std::string::npos) << r.output;
  const auto stray = runProcess(BONDSIM3D, {"--package-path", "/tmp"});
  EXPECT_EQ(stray.exitCode, 2);
  EXPECT_NE(stray.output.find("--save and --package-path go with --import-urdf"), std::string::npos)
      << stray.output;
}

}  // namespace
