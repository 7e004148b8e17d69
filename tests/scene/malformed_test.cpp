// every malformed_* fixture fails to load with a message naming file, line and element
#include <algorithm>
#include <set>

#include <gtest/gtest.h>

#include "bondsim/scene/scene_loader.h"
#include "bondsim/scene/stl_mesh.h"
#include "bondsim/scene/xml_reader.h"
#include "test_paths.h"

namespace bondsim::scene {
namespace {

struct Case {
  const char* file;     // fixture inside tests/scene/data
  const char* blamed;   // file named by the message (fixture inside data)
  int line;             // line named by the message (0: none)
  const char* element;  // element named, e.g. "<joint>"
  const char* text;     // further expected text
};

const Case kCases[] = {
    {"Robots/malformed_unknown_element.xml", nullptr, 3, "<jiont>", "not allowed inside <robot>"},
    // the same mistake in a file whose lines end with a lone CR (old Mac style)
    {"Robots/malformed_cr_line_ends.xml", nullptr, 3, "<jiont>", "not allowed inside <robot>"},
    {"Robots/malformed_double_bom.xml", nullptr, 1, "",
     "the text starts with two byte order marks"},
    {"Robots/malformed_unknown_attribute.xml", nullptr, 3, "<cylinder>",
     "unknown attribute 'radus'"},
    {"Robots/malformed_bad_number.xml", nullptr, 4, "<cylinder>",
     "attribute 'radius': expected a positive number, got 'abc'"},
    {"Robots/malformed_negative_radius.xml", nullptr, 3, "<sphere>", "got '-1'"},
    {"Robots/malformed_missing_required.xml", nullptr, 3, "<joint>",
     "missing required attribute 'name'"},
    {"Robots/malformed_duplicate_id.xml", nullptr, 5, "<sphere>",
     "duplicate id 2 (first used by <cuboid> at line 3)"},
    {"Robots/malformed_duplicate_joint_name.xml", nullptr, 4, "<joint>", "duplicate name 'A'"},
    {"Robots/malformed_missing_stl.xml", nullptr, 3, "<part>", "STL file not found: "},
    {"Robots/malformed_bad_stl.xml", nullptr, 4, "<part>", "cannot read STL: "},
    {"Objects/malformed_cycle_a.xml", "Objects/malformed_cycle_b.xml", 3, "<object>",
     "reference cycle: Objects/malformed_cycle_a.xml -> Objects/malformed_cycle_b.xml -> "
     "Objects/malformed_cycle_a.xml"},
    {"Projects/malformed_missing_reference.xml", nullptr, 4, "<object>",
     "no model file 'Objects/NoSuchObject.xml'"},
    {"Robots/malformed_syntax.xml", nullptr, 5, "</joint>", "XML syntax error"},
    {"Robots/malformed_bad_colour.xml", nullptr, 4, "<render>", "got 'blurple'"},
    {"Robots/malformed_zero_axis.xml", nullptr, 5, "<drive>", "the axis must not be zero"},
    {"Robots/malformed_tiny_axis.xml", nullptr, 5, "<drive>",
     "the axis is too short to give a direction (its length must be at least 1e-09), got "
     "'1e-200 0 0'"},
    {"Robots/malformed_bad_drive_type.xml", nullptr, 5, "<drive>",
     "expected one of rotation, translation, got 'screw'"},
    {"Robots/malformed_link_not_first.xml", nullptr, 5, "<link>",
     "must be the first child of <joint>"},
    {"Robots/malformed_render_unknown_ref.xml", nullptr, 5, "<render>",
     "ref 2 does not name a body or assembly above it in the same <joint>"},
    {"Robots/malformed_two_links.xml", nullptr, 5, "<link>", "at most 1 allowed inside <joint>"},
    {"Robots/malformed_link_order.xml", nullptr, 6, "<pre>",
     "must come before <drive> inside <link>"},
    {"Robots/malformed_unknown_root.xml", nullptr, 2, "<scene>", "unknown root element"},
    {"Projects/malformed_wrong_name.xml", nullptr, 3, "<object>",
     "'Objects/malformed_misnamed.xml' is named 'SomethingElse', expected 'malformed_misnamed'"},
    {"Projects/malformed_wrong_root_kind.xml", nullptr, 3, "<object>",
     "holds a <robot> root, expected <object>"},
    {"Projects/malformed_duplicate_path.xml", nullptr, 4, "<object>",
     "path 'Plain' is already used"},
    {"Robots/malformed_text_content.xml", nullptr, 3, "<joint>", "unexpected text content"},
    {"Robots/malformed_bad_profile.xml", nullptr, 3, "<revolution>", "at least two 'r z' pairs"},
    {"Robots/malformed_bad_id.xml", nullptr, 3, "<probe>", "expected a positive integer id"},
    {"Robots/malformed_path_escape.xml", nullptr, 3, "<part>", "must not contain empty or '..'"},
    {"Robots/malformed_element_in_project_only.xml", nullptr, 4, "<robot>",
     "not allowed inside <joint>"},
    {"Robots/malformed_opacity.xml", nullptr, 4, "<render>", "expected a number in [0, 1]"},
    {"Robots/malformed_size.xml", nullptr, 3, "<cuboid>", "expected three positive numbers"},
    {"Robots/malformed_resolution.xml", nullptr, 3, "<cylinder>", "integer from 3 to 4096"},
    {"Robots/malformed_german_decimal.xml", nullptr, 3, "<probe>",
     "expected three numbers 'x y z', got '0,5 0 0'"},
    // a bad body id is blamed on the body, not on the render that refers to it
    {"Robots/malformed_bad_body_id.xml", nullptr, 3, "<cuboid>",
     "attribute 'id': expected a positive integer id, got '2.5'"},
    // tessellation limits (docs/formats/scene.md, Limits on tessellation)
    {"Robots/malformed_sphere_resolution.xml", nullptr, 3, "<sphere>",
     "16777216 triangles (resolution 4096) are over the limit of 1000000 for one primitive"},
    {"Robots/malformed_long_profile.xml", nullptr, 3, "<revolution>",
     "1199600 triangles (resolution 200, 3000 profile points) are over the limit of 1000000 for "
     "one primitive"},
    {"Robots/malformed_triangle_budget.xml", nullptr, 12, "<render>",
     "with it the scene draws 5000000 triangles, over the budget of 4000000 for one scene"},
    {"Robots/malformed_assembly_doubling.xml", nullptr, 22, "<assembly>",
     "its bodies make more than the budget of 4000000 triangles for one scene"},
};

// readable test output instead of the bytes of the struct
void PrintTo(const Case& c, std::ostream* os) {
  *os << c.file;
}

class MalformedFixture : public ::testing::TestWithParam<Case> {};

TEST_P(MalformedFixture, MessageNamesFileLineAndElement) {
  const Case& c = GetParam();
  const auto file = test::dataRoot() / c.file;
  const auto blamed = (test::dataRoot() / (c.blamed ? c.blamed : c.file)).lexically_normal();
  try {
    loadScene(file);
    FAIL() << c.file << " loaded without error";
  } catch (const SceneError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.file(), blamed.string()) << what;
    EXPECT_EQ(e.line(), c.line) << what;
    EXPECT_NE(what.find(blamed.string() + ":" + std::to_string(c.line) + ": "), std::string::npos)
        << what;
    EXPECT_NE(what.find(c.element), std::string::npos) << what;
    EXPECT_NE(what.find(c.text), std::string::npos) << what;
  }
}

std::string caseName(const ::testing::TestParamInfo<Case>& info) {
  std::string name = std::filesystem::path(info.param.file).stem().string();
  std::replace_if(
      name.begin(), name.end(), [](char ch) { return !std::isalnum(ch); }, '_');
  return name;
}

INSTANTIATE_TEST_SUITE_P(AllFixtures, MalformedFixture, ::testing::ValuesIn(kCases), caseName);

// every malformed_*.xml fixture is in the table (the cycle's second file and the helper
// fixtures referenced by other cases are loaded through them)
TEST(MalformedFixtures, EveryFixtureIsListed) {
  std::set<std::string> listed;
  for (const Case& c : kCases) listed.insert(c.file);
  const std::set<std::string> helpers{"Objects/malformed_cycle_b.xml",
                                      "Objects/malformed_misnamed.xml",
                                      "Objects/malformed_is_robot.xml"};
  int fixtures = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(test::dataRoot())) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("malformed_", 0) != 0 || entry.path().extension() != ".xml") continue;
    ++fixtures;
    const std::string rel = entry.path().lexically_relative(test::dataRoot()).generic_string();
    EXPECT_TRUE(listed.count(rel) || helpers.count(rel)) << rel << " is not in the table";
  }
  EXPECT_GE(fixtures, 15);
}

TEST(MalformedFixture, EndlessSceneAndStlFilesAreRefusedAtTheSizeLimit) {
  // /dev/zero never ends: each read stops at its limit instead of filling the memory
  try {
    readFile("/dev/zero");
    FAIL() << "/dev/zero was read as a scene";
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()),
              "/dev/zero: the file is larger than the limit of 67108864 bytes");
  }
  try {
    readStl("/dev/zero");
    FAIL() << "/dev/zero was read as an STL file";
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()),
              "/dev/zero: the file is larger than the limit of 268435456 bytes");
  }
}

}  // namespace
}  // namespace bondsim::scene
