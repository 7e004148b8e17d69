// bondsim-cli arrange: a piled-up library component comes apart, keeps its meaning, and a second
// run changes nothing; bad arguments and files are refused by name
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "bondsim/bondgraph/library.h"
#include "bondsim/bondgraph/model_compare.h"
#include "bondsim/bondgraph/model_io.h"
#include "bondsim/diagram/component_ports.h"
#include "bondsim/diagram/geometry.h"
#include "run_process.h"
#include "test_files.h"

namespace {

namespace fs = std::filesystem;
using bondsim::testing::readText;
using bondsim::testing::runProcess;

const fs::path kLibrary = fs::path(BONDSIM_SOURCE_DIR) / "models/robotino/library";

// a scratch copy of the Robotino library with Wheel.bgc piled onto one point
fs::path pileUpWheel(const std::string& test) {
  const fs::path dir = fs::path(BONDSIM_BINARY_DIR) / ("cli_arrange_" + test);
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const auto& f : fs::directory_iterator(kLibrary))
    fs::copy_file(f.path(), dir / f.path().filename());
  auto def = bondsim::bondgraph::readComponentFile(dir / "Wheel.bgc");
  for (auto& c : def.document.components) c.placement.position = {100, 100};
  for (auto& p : def.document.ports) p.position = {20, 20};
  for (auto& b : def.document.signals) b.route.clear();
  bondsim::bondgraph::writeComponentFile(def, dir / "Wheel.bgc");
  return dir;
}

TEST(CliArrange, APileComesApartWithItsMeaningKept) {
  const fs::path dir = pileUpWheel("pile");
  const std::string file = (dir / "Wheel.bgc").string();
  auto same = bondsim::bondgraph::readComponentFile(file);  // the pile, to get the new places
  const auto r = runProcess(BONDSIM_CLI, {"arrange", file});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(r.output, "arranged " + file + ": 1 document\n");
  const auto arranged = bondsim::bondgraph::readComponentFile(file);
  // the same model once the new positions and corners are copied over
  for (std::size_t i = 0; i < same.document.components.size(); ++i)
    same.document.components[i].placement = arranged.document.components[i].placement;
  for (std::size_t i = 0; i < same.document.ports.size(); ++i)
    same.document.ports[i].position = arranged.document.ports[i].position;
  for (std::size_t i = 0; i < same.document.bonds.size(); ++i)
    same.document.bonds[i].route = arranged.document.bonds[i].route;
  for (std::size_t i = 0; i < same.document.signals.size(); ++i)
    same.document.signals[i].route = arranged.document.signals[i].route;
  EXPECT_EQ(bondsim::bondgraph::definitionDifference(same, arranged), "");
  // and no two footprints overlap
  const bondsim::bondgraph::Library library({dir});
  std::vector<bondsim::diagram::Rect> prints;
  for (const auto& c : arranged.document.components)
    prints.push_back(bondsim::diagram::footprint(
        c, bondsim::diagram::componentPorts(c, library, arranged.sourceFile)));
  for (std::size_t i = 0; i < prints.size(); ++i)
    for (std::size_t j = i + 1; j < prints.size(); ++j)
      EXPECT_FALSE(prints[i].overlaps(prints[j])) << arranged.document.components[i].name << " and "
                                                  << arranged.document.components[j].name;
}

TEST(CliArrange, ASecondRunChangesNothing) {
  const fs::path dir = pileUpWheel("twice");
  const std::string file = (dir / "Wheel.bgc").string();
  ASSERT_EQ(runProcess(BONDSIM_CLI, {"arrange", file}).exitCode, 0);
  const std::string once = readText(file);
  ASSERT_EQ(runProcess(BONDSIM_CLI, {"arrange", file}).exitCode, 0);
  EXPECT_EQ(readText(file), once);
}

TEST(CliArrange, BadArgumentsAndFilesAreRefusedByName) {
  auto r = runProcess(BONDSIM_CLI, {"arrange"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.output, "bondsim-cli: arrange needs at least one FILE (.bgm or .bgc)\n");
  r = runProcess(BONDSIM_CLI, {"arrange", "notes.txt"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.output, "bondsim-cli: arrange takes .bgm and .bgc files, not 'notes.txt'\n");
  const fs::path bad = fs::path(BONDSIM_BINARY_DIR) / "cli_arrange_malformed_cut.bgm";
  std::ofstream(bad)
      << "<?xml version=\"1.0\"?>\n<bondgraph version=\"1\" name=\"x\">\n<document>\n";
  r = runProcess(BONDSIM_CLI, {"arrange", bad.string()});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("bondsim-cli: arrange " + bad.string() + ": " + bad.string() + ":"),
            std::string::npos)
      << r.output;
}

}  // namespace
