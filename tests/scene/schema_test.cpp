#include "bondsim/scene/schema.h"

#include <algorithm>
#include <set>

#include <gtest/gtest.h>

#include "bondsim/scene/document_validator.h"
#include "bondsim/scene/xml_reader.h"
#include "bondsim/scene/xml_writer.h"

namespace bondsim::scene {
namespace {

bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

TEST(Schema, RootsAndChildren) {
  const Schema& s = Schema::scene();
  EXPECT_EQ(s.rootNames(), (std::vector<std::string>{"robot", "object", "tool", "project"}));
  const auto joint = s.allowedChildren("joint");
  ASSERT_FALSE(joint.empty());
  EXPECT_EQ(joint.front(), "link");
  for (const char* c :
       {"part", "cuboid", "revolution", "assembly", "render", "probe", "joint", "object", "tool"}) {
    EXPECT_TRUE(contains(joint, c)) << c;
  }
  EXPECT_FALSE(contains(joint, "robot"));
  EXPECT_EQ(s.allowedChildren("project", ElementRole::Root),
            (std::vector<std::string>{"object", "robot", "tool"}));
  EXPECT_EQ(s.allowedChildren("link"), (std::vector<std::string>{"pre", "drive", "post"}));
  EXPECT_EQ(s.allowedChildren("robot"), (std::vector<std::string>{"base"}));  // a reference
  EXPECT_TRUE(s.allowedChildren("nonsense").empty());
}

TEST(Schema, AttributesWithTypes) {
  const Schema& s = Schema::scene();
  const auto attrs = s.allowedAttributes("cylinder");
  ASSERT_EQ(attrs.size(), 5u);
  EXPECT_EQ(attrs[0].name, "id");
  EXPECT_EQ(attrs[0].type, ValueType::Id);
  EXPECT_TRUE(attrs[0].required);
  EXPECT_EQ(attrs[2].name, "radius");
  EXPECT_EQ(valueTypeName(attrs[2].type), "positive double");
  EXPECT_EQ(attrs[4].name, "resolution");
  EXPECT_FALSE(attrs[4].required);
  EXPECT_EQ(attrs[4].defaultValue, "24");
  const AttributeSpec* type = s.element("drive")->attribute("type");
  ASSERT_NE(type, nullptr);
  EXPECT_EQ(type->choices, (std::vector<std::string>{"rotation", "translation"}));
  EXPECT_EQ(s.allowedAttributes("robot", ElementRole::Root).size(), 2u);
  EXPECT_EQ(s.allowedAttributes("robot")[1].name, "instance");
  // every attribute has a description for the editor
  for (const auto& e : s.elements()) {
    EXPECT_FALSE(e.description.empty()) << e.name;
    for (const auto& a : e.attributes) EXPECT_FALSE(a.description.empty()) << e.name << a.name;
  }
}

TEST(Schema, ValidateMessages) {
  const Schema& s = Schema::scene();
  const AttributeSpec& radius = *s.element("sphere")->attribute("radius");
  EXPECT_EQ(radius.validate("0.5"), "");
  EXPECT_EQ(radius.validate("0"), "expected a positive number, got '0'");
  const AttributeSpec& color = *s.element("render")->attribute("color");
  EXPECT_EQ(color.validate("red"), "");
  EXPECT_EQ(color.validate("0 0.5 1"), "");
  EXPECT_NE(color.validate("red green"), "");
  const AttributeSpec& ref = *s.element("assembly")->attribute("ref");
  EXPECT_EQ(ref.validate("1 2 3"), "");
  EXPECT_NE(ref.validate("1 2.5"), "");
  EXPECT_NE(ref.validate(""), "");
  const AttributeSpec& file = *s.element("part")->attribute("file");
  EXPECT_EQ(file.validate("robotino/chassis.stl"), "");
  EXPECT_NE(file.validate("/etc/passwd"), "");
  EXPECT_NE(file.validate("a//b.stl"), "");
  const AttributeSpec& name = *s.element("joint")->attribute("name");
  EXPECT_EQ(name.validate("Axle_1.a-b"), "");
  EXPECT_NE(name.validate("a/b"), "");
  EXPECT_NE(name.validate("a b"), "");
}

// a document with every element and every attribute of the schema at least once
const char* kEverything = R"(<?xml version="1.0" encoding="UTF-8"?>
<project id="1" name="All">
  <object name="Ground" instance="Floor">
    <base>
      <translate xyz="0 0 1"/>
      <rotate axis="0 0 1" angle="90"/>
    </base>
  </object>
  <robot name="Arm" instance="Left"/>
  <tool name="Gripper" instance="G"/>
</project>
)";

const char* kRobot = R"(<?xml version="1.0" encoding="UTF-8"?>
<robot id="7" name="Everything">
  <joint id="1" name="J" value="0.5">
    <link>
      <pre>
        <translate xyz="1 2 3"/>
        <rotate axis="1 0 0" angle="-45.5"/>
      </pre>
      <drive type="translation" axis="0 0 1"/>
      <post>
        <rotate axis="0 1 0" angle="30"/>
      </post>
    </link>
    <part id="2" name="p" file="a/b.stl" scale="0.001"/>
    <cuboid id="3" name="c" size="1 2 3"/>
    <cylinder id="4" name="cy" radius="0.1" height="0.2" resolution="12"/>
    <cone id="5" name="co" radius="0.1" height="0.2" resolution="8"/>
    <sphere id="6" name="s" radius="0.3" resolution="16"/>
    <revolution id="8" name="r" points="0 0 0.1 0 0.1 0.1 0 0.1" resolution="6"/>
    <assembly id="9" name="a" ref="2 3 4 5 6 8">
      <translate xyz="0 0 1"/>
      <rotate axis="0 0 1" angle="10"/>
    </assembly>
    <render id="10" ref="9" color="tomato" opacity="0.25"/>
    <probe id="11" name="tip" position="0 0 0.5"/>
    <joint id="12" name="K" lower="-1.5" upper="2" effort="30" velocity="1.5" damping="0.2" friction="0.05"/>
    <object name="Wheel" instance="W">
      <base>
        <translate xyz="1 0 0"/>
      </base>
    </object>
    <tool name="Gripper"/>
  </joint>
</robot>
)";

const char* kObject = R"(<?xml version="1.0" encoding="UTF-8"?>
<object id="3" name="Wheel">
  <sphere id="1" radius="1"/>
</object>
)";

const char* kTool = R"(<?xml version="1.0" encoding="UTF-8"?>
<tool id="4" name="Gripper">
  <probe id="1" name="grip"/>
</tool>
)";

TEST(Schema, EveryElementAndAttributeRoundTrips) {
  std::set<std::pair<std::string, std::string>> seen;  // (element, attribute or "")
  for (const char* text : {kEverything, kRobot, kObject, kTool}) {
    const Document doc = readString(text, "everything.xml");
    EXPECT_NO_THROW(validateDocument(doc));
    const std::string written = writeString(*doc.root);
    EXPECT_EQ(written, text);
    const Document again = readString(written, "again.xml");
    EXPECT_TRUE(sameContent(*doc.root, *again.root));
    std::vector<const Element*> todo{doc.root.get()};
    while (!todo.empty()) {
      const Element* e = todo.back();
      todo.pop_back();
      seen.insert({e->name, ""});
      for (const auto& a : e->attributes) seen.insert({e->name, a.name});
      for (const auto& c : e->children) todo.push_back(c.get());
    }
  }
  for (const auto& spec : Schema::scene().elements()) {
    EXPECT_TRUE(seen.count({spec.name, ""})) << "element " << spec.name << " not covered";
    for (const auto& a : spec.attributes) {
      EXPECT_TRUE(seen.count({spec.name, a.name})) << spec.name << "@" << a.name << " not covered";
    }
  }
}

}  // namespace
}  // namespace bondsim::scene
