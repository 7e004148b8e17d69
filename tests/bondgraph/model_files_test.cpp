// every model and library file in the repository reads, checks, saves and reloads unchanged
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "bondsim/bondgraph/library.h"
#include "bondsim/bondgraph/model_compare.h"
#include "bondsim/bondgraph/model_io.h"

namespace bondsim::bondgraph {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> modelFiles(const char* extension) {
  std::vector<fs::path> out;
  for (const auto& entry :
       fs::recursive_directory_iterator(fs::path(BONDSIM_SOURCE_DIR) / "models")) {
    if (entry.is_regular_file() && entry.path().extension() == extension)
      out.push_back(entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(BONDSIM_BINARY_DIR) / "test-scratch" / "model_files";
  fs::create_directories(dir);
  return dir / name;
}

TEST(ModelFiles, TheExpectedExamplesExist) {
  const fs::path root = fs::path(BONDSIM_SOURCE_DIR) / "models";
  for (const char* name :
       {"examples/rlc.bgm", "examples/mass_spring_damper.bgm", "examples/dc_motor.bgm",
        "examples/hierarchical_vector.bgm", "examples/tutorial/dc_motor_speed.bgm"}) {
    EXPECT_TRUE(fs::is_regular_file(root / name)) << name;
  }
  EXPECT_GE(modelFiles(".bgc").size(), 1u);
}

TEST(ModelFiles, EveryModelRoundTrips) {
  const std::vector<fs::path> files = modelFiles(".bgm");
  ASSERT_GE(files.size(), 4u);
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    const Model model = readModelFile(file);
    EXPECT_NO_THROW(checkReferences(model, Library::forModel(model)));
    // the committed file is already in the writer's canonical form
    EXPECT_EQ(writeModelString(model), slurp(file));
    const fs::path copy = scratch(file.filename().string());
    writeModelFile(model, copy);
    const Model again = readModelFile(copy);
    EXPECT_EQ(modelDifference(model, again), "");
    EXPECT_EQ(writeModelString(again), slurp(copy));
  }
}

TEST(ModelFiles, EveryLibraryComponentRoundTrips) {
  const std::vector<fs::path> files = modelFiles(".bgc");
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    const ComponentDefinition definition = readComponentFile(file);
    EXPECT_EQ(definition.name, file.stem().string());
    EXPECT_NO_THROW(checkReferences(definition, Library({file.parent_path()})));
    EXPECT_EQ(writeComponentString(definition), slurp(file));
    const fs::path copy = scratch(file.filename().string());
    writeComponentFile(definition, copy);
    const ComponentDefinition again = readComponentFile(copy);
    EXPECT_EQ(definitionDifference(definition, again), "");
    EXPECT_EQ(writeComponentString(again), slurp(copy));
  }
}

TEST(ModelFiles, TheFormatDocumentShowsTheRlcModelVerbatim) {
  const std::string doc = slurp(fs::path(BONDSIM_SOURCE_DIR) / "docs/formats/bond-graph.md");
  const std::string marker = "<!-- the block below is models/examples/rlc.bgm";
  const auto at = doc.find(marker);
  ASSERT_NE(at, std::string::npos);
  const auto start = doc.find("```xml\n", at);
  ASSERT_NE(start, std::string::npos);
  const auto end = doc.find("```", start + 7);
  ASSERT_NE(end, std::string::npos);
  const std::string block = doc.substr(start + 7, end - start - 7);
  EXPECT_EQ(block, slurp(fs::path(BONDSIM_SOURCE_DIR) / "models/examples/rlc.bgm"));
  EXPECT_NO_THROW(readModelString(block, "bond-graph.md"));
}

}  // namespace
}  // namespace bondsim::bondgraph
