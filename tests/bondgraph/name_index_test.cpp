// the reader's duplicate checks: one hash probe per name, so 100k parameters cost 100k probes
// (the pairwise check they replace made 5e9 comparisons), and a duplicate names both lines
#include "name_index.h"

#include <gtest/gtest.h>

#include <string>

#include "bondsim/bondgraph/model_error.h"
#include "bondsim/bondgraph/model_io.h"

namespace bondsim::bondgraph {
namespace {

constexpr int kParameters = 100000;

// a model with `count` parameters p0, p1, ... on lines 3, 4, ...; `repeat` adds one more line
// repeating that parameter's name
std::string manyParameters(int count, int repeat = -1) {
  std::string xml =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<bondgraph version=\"1\" name=\"m\">\n";
  for (int i = 0; i < count; ++i) {
    xml += "  <parameter name=\"p" + std::to_string(i) + "\" value=\"1\"/>\n";
  }
  if (repeat >= 0) xml += "  <parameter name=\"p" + std::to_string(repeat) + "\" value=\"2\"/>\n";
  xml += "  <document>\n    <component name=\"S\" kind=\"SE\" x=\"0\" y=\"0\"/>\n  </document>\n";
  return xml + "</bondgraph>\n";
}

TEST(NameIndex, GivesTheFirstLineOfARepeatedName) {
  detail::NameIndex index;
  EXPECT_FALSE(index.add("a", 3));
  EXPECT_FALSE(index.add("b", 4));
  EXPECT_EQ(index.add("a", 9), 3);
  EXPECT_EQ(index.add("a", 12), 3);
}

TEST(NameIndex, AHundredThousandParametersTakeOneProbeEach) {
  const std::string xml = manyParameters(kParameters);
  const long long before = detail::NameIndex::probes();
  const Model model = readModelString(xml, "many.bgm");
  const long long probes = detail::NameIndex::probes() - before;
  ASSERT_EQ(model.root.parameters.size(), static_cast<std::size_t>(kParameters));
  // one per parameter and one for the component S
  EXPECT_EQ(probes, kParameters + 1);
}

TEST(NameIndex, ADuplicateAfterAHundredThousandParametersNamesBothLines) {
  try {
    readModelString(manyParameters(kParameters, 12345), "many.bgm");
    FAIL() << "the repeated parameter was accepted";
  } catch (const ModelError& e) {
    EXPECT_EQ(e.line(), 3 + kParameters);
    EXPECT_NE(std::string(e.what()).find("duplicate parameter name 'p12345' (first on line " +
                                         std::to_string(3 + 12345) + ")"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace bondsim::bondgraph
