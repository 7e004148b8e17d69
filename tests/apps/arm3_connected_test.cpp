// the second mechanism end to end: models/arm3's bond-graph model drives its imported URDF scene
// in bondsim3d --serve over the pipe at 20 frames per simulated second, and the tool probe the
// viewer sends back equals the model's own forward kinematics of the frame before
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "run_process.h"
#include "test_files.h"

namespace {

using namespace bondsim::testing;

const std::string kArm = std::string(BONDSIM_SOURCE_DIR) + "/models/arm3/";
const std::string kOut = std::string(BONDSIM_BINARY_DIR) + "/test-output";

// column name -> index, from the CSV's header line
std::map<std::string, std::size_t> columns(const std::string& csv) {
  std::istringstream text(readText(csv));
  std::string header, name;
  std::getline(text, header);
  std::istringstream cells(header);
  std::map<std::string, std::size_t> out;
  for (std::size_t i = 0; std::getline(cells, name, ','); ++i) out[name] = i;
  return out;
}

TEST(Arm3Connected, ToolProbeEqualsTheModelsKinematicsOneFrameEarlier) {
  const std::string name = "arm3-" + std::to_string(getpid());
  const std::string mp4 = kOut + "/" + name + ".mp4", csv = kOut + "/" + name + ".csv";
  std::filesystem::create_directories(kOut);
  std::filesystem::remove(mp4);
  const int viewer = startProcess(BONDSIM3D,
                                  {"--serve", name, "--sessions", "1", "--record", mp4, "--size",
                                   "320x240", kArm + "Projects/Arm3.xml"},
                                  kOut + "/" + name + ".log");
  const auto r =
      runProcess(BONDSIM_CLI, {"run", kArm + "arm3.bgm", "--connect", name, "--pace", "fast",
                               "--fps", "20", "--viewer-timeout", "60", "--out", csv});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  ASSERT_EQ(waitProcessFor(viewer, 60), 0) << readText(kOut + "/" + name + ".log");
  // 5 s at 20 frames per second, every one answered
  EXPECT_NE(r.output.find("101 frames sent, 101 replies"), std::string::npos) << r.output;
  EXPECT_GT(std::filesystem::file_size(mp4), 10000u);

  const auto col = columns(csv);
  for (const char* c : {"time", "Viewer.tx", "Viewer.ty", "Viewer.tz", "Viewer.tt", "tipx", "tipy",
                        "tipz", "tip_err"}) {
    ASSERT_EQ(col.count(c), 1u) << c;
  }
  const auto rows = readCsvRows(csv);
  ASSERT_EQ(rows.size(), 101u);
  double worst = 0.0;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    // the reply of row k answers the frame of row k-1
    EXPECT_NEAR(rows[k][col.at("Viewer.tt")], rows[k - 1][col.at("time")], 1e-12) << k;
    for (const auto& [probe, fk] : {std::pair{"Viewer.tx", "tipx"}, std::pair{"Viewer.ty", "tipy"},
                                    std::pair{"Viewer.tz", "tipz"}}) {
      const double d = std::abs(rows[k][col.at(probe)] - rows[k - 1][col.at(fk)]);
      EXPECT_LE(d, 1e-9) << probe << " at row " << k;
      worst = std::max(worst, d);
    }
  }
  std::printf("largest |tool probe - model kinematics one frame earlier|: %.3g m\n", worst);
  // the arm follows its plan within millimetres and has reached the goal at the end
  double largest = 0.0;
  for (const auto& row : rows) largest = std::max(largest, row[col.at("tip_err")]);
  std::printf("largest tool-tip tracking error: %.3f mm, at the end %.3f mm\n", largest,
              rows.back()[col.at("tip_err")]);
  EXPECT_LT(largest, 5.0);
  EXPECT_LT(rows.back()[col.at("tip_err")], 0.2);
}

}  // namespace
