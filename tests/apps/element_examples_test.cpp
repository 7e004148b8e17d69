// docs/elements.md: every component kind has a section and a minimal example, and each
// example's `value` outputs match the closed forms written beside them (`exact` outputs)
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "bondsim/bondgraph/element_kind.h"
#include "csv_table.h"
#include "run_process.h"
#include "test_files.h"

namespace {

namespace fs = std::filesystem;
using bondsim::bondgraph::ElementKind;

const fs::path kDocs = fs::path(BONDSIM_SOURCE_DIR) / "docs";

// every kind the library knows
std::vector<ElementKind> allKinds() {
  std::vector<ElementKind> kinds;
  for (int k = static_cast<int>(ElementKind::SE); k <= static_cast<int>(ElementKind::Word); ++k) {
    kinds.push_back(static_cast<ElementKind>(k));
  }
  return kinds;
}

// the example's file name: the kind's name, with 0 and 1 spelt out and '-' as '_'
std::string exampleName(ElementKind kind) {
  std::string name(bondsim::bondgraph::kindName(kind));
  if (name == "0") return "zero_junction";
  if (name == "1") return "one_junction";
  for (char& c : name) c = c == '-' ? '_' : static_cast<char>(std::tolower(c));
  return name;
}

class ElementExample : public ::testing::TestWithParam<ElementKind> {};

TEST_P(ElementExample, IsDocumentedAndMatchesItsClosedForm) {
  const std::string kind(bondsim::bondgraph::kindName(GetParam()));
  const std::string name = exampleName(GetParam());
  const std::string doc = bondsim::testing::readText((kDocs / "elements.md").string());
  const bool section = doc.find("\n### " + kind + ":") != std::string::npos ||
                       doc.find("\n### " + kind + "\n") != std::string::npos;
  EXPECT_TRUE(section) << "no section for " << kind;
  EXPECT_NE(doc.find("(elements/" + name + ".bgm)"), std::string::npos) << "no link to " << name;

  const fs::path model = kDocs / "elements" / (name + ".bgm");
  ASSERT_TRUE(fs::exists(model)) << model;
  EXPECT_NE(bondsim::testing::readText(model.string()).find("kind=\"" + kind + "\""),
            std::string::npos)
      << model << " does not use " << kind;
  const fs::path csv = fs::path(BONDSIM_BINARY_DIR) / ("element_" + name + ".csv");
  fs::remove(csv);
  const auto r = bondsim::testing::runProcess(
      BONDSIM_CLI, {"run", model.string(), "--out", csv.string(), "--quiet"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto table = bondsim::testing::readCsvTable(csv.string());
  ASSERT_FALSE(table["time"].empty());
  int checked = 0;
  for (const std::string& column : table.names) {
    if (column.rfind("value", 0) != 0) continue;
    const auto& value = table[column];
    const auto& exact = table["exact" + column.substr(5)];
    for (size_t i = 0; i < value.size(); ++i) {
      ASSERT_NEAR(value[i], exact[i], 1e-6 * (1 + std::abs(exact[i])))
          << column << " at t = " << table["time"][i];
    }
    ++checked;
  }
  EXPECT_GE(checked, 1) << model << " has no value output";
}

INSTANTIATE_TEST_SUITE_P(AllKinds, ElementExample, ::testing::ValuesIn(allKinds()),
                         [](const auto& info) { return exampleName(info.param); });

}  // namespace
