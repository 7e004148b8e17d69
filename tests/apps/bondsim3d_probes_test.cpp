// bondsim3d --print-probes against libs/scene's kinematics computed in this process
#include <gtest/gtest.h>

#include <charconv>
#include <cstdlib>
#include <map>
#include <regex>
#include <string>

#include "bondsim/scene/kinematics.h"
#include "bondsim/scene/scene_loader.h"
#include "probes_json.h"
#include "run_process.h"

namespace {

using bondsim::testing::parseProbesJson;
using bondsim::testing::runProcess;

const std::string kRobotino = BONDSIM_SOURCE_DIR "/models/robotino/Projects/Robotino.xml";
const std::string kArm = BONDSIM_SOURCE_DIR "/tests/render/data/Robots/NestedArm.xml";

// runs the app with --set for every value and checks each probe against Kinematics
void expectProbesMatch(const std::string& file, const std::map<std::string, double>& values) {
  std::vector<std::string> args = {"--project", file, "--print-probes"};
  for (const auto& [path, v] : values) {
    char buffer[64];
    const auto r = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::general, 17);
    args.push_back("--set");
    args.push_back(path + "=" + std::string(buffer, r.ptr));
  }
  const auto result = runProcess(BONDSIM3D, args);
  ASSERT_EQ(result.exitCode, 0) << result.output;
  const auto probes = parseProbesJson(result.output);

  const bondsim::scene::SceneInstance scene = bondsim::scene::loadScene(file);
  bondsim::scene::Kinematics kin(scene);
  kin.setJointValues({values.begin(), values.end()});
  kin.update();
  ASSERT_EQ(probes.size(), scene.probes.size()) << result.output;
  ASSERT_FALSE(probes.empty());
  for (size_t i = 0; i < scene.probes.size(); ++i) {
    const auto found = probes.find(scene.probes[i].path);
    ASSERT_NE(found, probes.end()) << scene.probes[i].path << "\n" << result.output;
    const auto expected = kin.probeWorld(i);
    EXPECT_NEAR(found->second[0], expected.x, 1e-12) << scene.probes[i].path;
    EXPECT_NEAR(found->second[1], expected.y, 1e-12) << scene.probes[i].path;
    EXPECT_NEAR(found->second[2], expected.z, 1e-12) << scene.probes[i].path;
  }
}

TEST(Bondsim3dProbes, RobotinoAtKnownJointValuesMatchesKinematics) {
  expectProbesMatch(kRobotino, {{"Robotino/X", 0.25},
                                {"Robotino/Y", -0.125},
                                {"Robotino/Phi", 0.7},
                                {"Robotino/Axle1", 1.3},
                                {"Robotino/Axle1/Wheel_1/Roller3", 0.4}});
}

TEST(Bondsim3dProbes, RobotinoCentreMovesWithTheChassis) {
  const auto r = runProcess(BONDSIM3D, {"--project", kRobotino, "--set", "Robotino/X=0.5", "--set",
                                        "Robotino/Y=0.25", "--print-probes"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto probes = parseProbesJson(r.output);
  ASSERT_EQ(probes.count("Robotino/center"), 1u) << r.output;
  // the chassis centre sits at the translations, 3 cm above the floor (the project's base)
  EXPECT_NEAR(probes.at("Robotino/center")[0], 0.5, 1e-15);
  EXPECT_NEAR(probes.at("Robotino/center")[1], 0.25, 1e-15);
  EXPECT_NEAR(probes.at("Robotino/center")[2], 0.03, 1e-15);
}

TEST(Bondsim3dProbes, NestedJointsAtNonZeroValuesMatchKinematics) {
  expectProbesMatch(
      kArm, {{"NestedArm/Turn", 0.7}, {"NestedArm/Elbow", -0.6}, {"NestedArm/Reach", 0.15}});
}

TEST(Bondsim3dProbes, FullPrecisionWhateverTheLocale) {
  // a German numeric locale must not turn the decimal point into a comma
  ::setenv("LC_ALL", "de_DE.UTF-8", 1);
  const auto r =
      runProcess(BONDSIM3D, {"--project", kArm, "--set", "NestedArm/Turn=0.1", "--print-probes"});
  ::unsetenv("LC_ALL");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_FALSE(std::regex_search(r.output, std::regex(R"(\d,\d)"))) << r.output;
  const auto probes = parseProbesJson(r.output);
  ASSERT_EQ(probes.count("NestedArm/tip"), 1u) << r.output;
  // y = 1.16 sin(0.1) = 0.1158...: printed with seventeen significant digits
  EXPECT_TRUE(std::regex_search(r.output, std::regex(R"(, 0\.1\d{16},)"))) << r.output;
}

TEST(Bondsim3dProbes, UnknownJointPathIsAFileErrorNamingThePath) {
  const auto r =
      runProcess(BONDSIM3D, {"--project", kArm, "--set", "NestedArm/Knee=1", "--print-probes"});
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("NestedArm/Knee"), std::string::npos) << r.output;
}

TEST(Bondsim3dProbes, MalformedSetIsAUsageError) {
  const auto r = runProcess(BONDSIM3D, {"--project", kArm, "--set", "NestedArm/Turn=abc"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find("--set expects PATH=VALUE"), std::string::npos) << r.output;
  EXPECT_EQ(runProcess(BONDSIM3D, {"--set", "=1"}).exitCode, 2);
}

TEST(Bondsim3dProbes, MissingProjectNamesTheFile) {
  const auto r =
      runProcess(BONDSIM3D, {"--project", "/nonexistent/Projects/P.xml", "--print-probes"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("/nonexistent/Projects/P.xml"), std::string::npos) << r.output;
}

}  // namespace
