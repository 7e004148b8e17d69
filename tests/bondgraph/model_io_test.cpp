// reading and writing models and library components: round trips and the exact text
#include "bondsim/bondgraph/model_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "bondsim/bondgraph/model_compare.h"
#include "sample_model.h"

namespace bondsim::bondgraph {
namespace {

using testing::sampleModel;

TEST(ModelIo, EveryElementAndAttributeRoundTrips) {
  const Model original = sampleModel();
  const std::string text = writeModelString(original);
  const Model read = readModelString(text, "sample.bgm");
  EXPECT_EQ(modelDifference(original, read), "");
  EXPECT_TRUE(sameModel(original, read));
  EXPECT_EQ(read.sourceFile, "sample.bgm");
  // spot checks of fields that equality might hide behind defaults
  const Component* j1 = read.root.component("J1");
  ASSERT_NE(j1, nullptr);
  EXPECT_EQ(j1->placement.rotation, 90);
  EXPECT_TRUE(j1->placement.flipped);
  EXPECT_EQ(j1->ports[3].spec.kind, PortKind::SignalOut);
  EXPECT_EQ(j1->ports[2].side, "top");
  EXPECT_EQ(j1->ports[2].offset, 0.25);
  const Component* body = read.root.component("Body");
  ASSERT_NE(body, nullptr);
  ASSERT_NE(body->document, nullptr);
  EXPECT_EQ(body->document->ports[1].position, (Point{590.5, 150}));
  EXPECT_EQ(body->document->ports[0].port.spec.dimension, 2);
  EXPECT_EQ(body->document->bonds[0].from, (EndPoint{"", "p", 0}));
  EXPECT_EQ(read.root.component("R1")->placement.position.x, 1.0 / 3.0);
  EXPECT_EQ(read.root.component("Spare")->reference, "Wheel");
  EXPECT_EQ(read.description, original.description);
  EXPECT_EQ(read.run.absTol, 2.5e-7);
  EXPECT_TRUE(read.run.suppressAlgebraicErrorTest);
}

TEST(ModelIo, RewritingIsByteIdentical) {
  const std::string first = writeModelString(sampleModel());
  const std::string second = writeModelString(readModelString(first, "a.bgm"));
  EXPECT_EQ(first, second);
  EXPECT_EQ(writeModelString(readModelString(second, "b.bgm")), second);
}

TEST(ModelIo, ADifferenceIsLocated) {
  const Model a = sampleModel();
  Model b = sampleModel();
  b.root.components[2].properties[0].value = "q";
  EXPECT_EQ(modelDifference(a, b), "root: components[2] 'C1': properties");
  b = sampleModel();
  b.root.components[4].document->bonds[0].route.clear();
  EXPECT_EQ(modelDifference(a, b), "root: components[4] 'Body': document: bonds");
}

TEST(ModelIo, SourceLinesAreRecorded) {
  const Model m = readModelString(writeModelString(sampleModel()), "sample.bgm");
  const std::string text = writeModelString(m);
  // the line of each component is the line where its start tag is written
  for (const Component& c : m.root.components) {
    const auto at = text.find("<component name=\"" + c.name + "\"");
    ASSERT_NE(at, std::string::npos);
    EXPECT_EQ(c.line, 1 + std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'))
        << c.name;
  }
  EXPECT_GT(m.root.bonds.front().line, m.root.components.back().line);
  EXPECT_GT(m.outputs.front().line, m.root.signals.back().line);
  // declaration, root, a three-line description, two libraries, run: the first parameter is on line
  // 9
  EXPECT_EQ(m.root.parameters.front().line, 9);
}

TEST(ModelIo, TheWrittenTextHasTheFixedLayout) {
  Model m;
  m.name = "tiny";
  Component se;
  se.name = "U";
  se.kind = ElementKind::SE;
  se.placement = {{10, 20.5}, 0, false};
  se.properties = {{"e", "t < 1 ? 0 : 2"}};
  Component c;
  c.name = "C1";
  c.kind = ElementKind::C;
  c.placement = {{-30, 0.1}, 270, true};
  m.root.components.push_back(std::move(se));
  m.root.components.push_back(std::move(c));
  m.root.bonds.push_back({{"U", "p", -1}, {"C1", "p", -1}, {{0, 1e-7}}, 0});
  m.outputs.push_back({"q", "C1.q", 0, ""});
  EXPECT_EQ(
      writeModelString(m),
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<bondgraph version=\"1\" name=\"tiny\">\n"
      "  <run end=\"10\" interval=\"0.01\" max-step=\"0\" rtol=\"1e-06\" atol=\"1e-06\"/>\n"
      "  <document>\n"
      "    <component name=\"U\" kind=\"SE\" x=\"10\" y=\"20.5\">\n"
      "      <property name=\"e\" value=\"t &lt; 1 ? 0 : 2\"/>\n"
      "    </component>\n"
      "    <component name=\"C1\" kind=\"C\" x=\"-30\" y=\"0.1\" rotation=\"270\" flip=\"true\"/>\n"
      "    <bond from=\"U.p\" to=\"C1.p\">\n"
      "      <point x=\"0\" y=\"1e-07\"/>\n"
      "    </bond>\n"
      "  </document>\n"
      "  <output name=\"q\" expression=\"C1.q\"/>\n"
      "</bondgraph>\n");
}

TEST(ModelIo, OptionalAttributesTakeTheirDefaults) {
  const Model m = readModelString(
      "<bondgraph version=\"1\" name=\"d\"><document>"
      "<component name=\"J\" kind=\"0\"><port name=\"a\" direction=\"in\"/></component>"
      "</document></bondgraph>",
      "defaults.bgm");
  EXPECT_EQ(m.run, RunSettings{});
  const Component& j = m.root.components.at(0);
  EXPECT_EQ(j.placement, Placement{});
  ASSERT_EQ(j.ports.size(), 1u);
  EXPECT_EQ(j.ports[0].spec.kind, PortKind::Power);
  EXPECT_EQ(j.ports[0].spec.dimension, 1);
  EXPECT_EQ(j.ports[0].side, "left");
  EXPECT_EQ(j.ports[0].offset, 0.5);
}

TEST(ModelIo, NumbersRoundTripExactly) {
  std::mt19937_64 random(42);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-300, 300);
  Model m;
  m.name = "numbers";
  for (int i = 0; i < 300; ++i) {
    Component c;
    c.name = "C" + std::to_string(i);
    c.kind = ElementKind::C;
    c.placement.position = {std::ldexp(mantissa(random), exponent(random)), mantissa(random) * 1e3};
    m.root.components.push_back(std::move(c));
  }
  const Model read = readModelString(writeModelString(m), "numbers.bgm");
  ASSERT_EQ(read.root.components.size(), m.root.components.size());
  for (std::size_t i = 0; i < m.root.components.size(); ++i) {
    EXPECT_EQ(read.root.components[i].placement.position, m.root.components[i].placement.position);
  }
}

TEST(ModelIo, ALibraryComponentRoundTrips) {
  ComponentDefinition d;
  d.name = "Wheel";
  d.description = "A wheel & its hub";
  d.ports = {testing::power("hub", PowerDirection::In, 1, "top", 0.5),
             testing::signal("w", PortKind::SignalOut, 1, "right", 0.2)};
  d.document.parameters = {{"radius", "0.1", "m", 0}};
  d.document.ports = {{d.ports[0], {300, 10}}, {d.ports[1], {590, 200}}};
  Component j;
  j.name = "J";
  j.kind = ElementKind::OneJunction;
  j.ports = {testing::power("a", PowerDirection::In), testing::signal("w", PortKind::SignalOut)};
  Component inertia;
  inertia.name = "Rim";
  inertia.kind = ElementKind::I;
  inertia.properties = {{"f", "p/radius"}};
  j.ports.push_back(testing::power("r", PowerDirection::Out));
  d.document.components.push_back(std::move(j));
  d.document.components.push_back(std::move(inertia));
  d.document.bonds = {{{"", "hub", -1}, {"J", "a", -1}, {}, 0},
                      {{"J", "r", -1}, {"Rim", "p", -1}, {}, 0}};
  d.document.signals = {{{"J", "w", -1}, {"", "w", -1}, {{400, 200}}, 0}};
  const std::string text = writeComponentString(d);
  const ComponentDefinition read = readComponentString(text, "Wheel.bgc");
  EXPECT_EQ(definitionDifference(d, read), "");
  EXPECT_EQ(writeComponentString(read), text);
  EXPECT_NE(text.find("<component-definition version=\"1\" name=\"Wheel\">"), std::string::npos);
}

TEST(ModelIo, ErrorsInAStringNameTheSource) {
  try {
    readModelString(
        "<bondgraph version=\"1\" name=\"x\">\n<document>\n<component name=\"R1\" kind=\"Q\"/>"
        "\n</document>\n</bondgraph>",
        "model.bgm");
    FAIL() << "accepted";
  } catch (const ModelError& e) {
    EXPECT_STREQ(e.what(), "model.bgm:3: <component name=\"R1\">: unknown kind 'Q'");
  }
}

TEST(ModelIo, WindowsLineEndsKeepLineNumbers) {
  try {
    readModelString(
        "<bondgraph version=\"1\" name=\"x\">\r\n<description>a\r\nb</description>\r\n"
        "<document>\r\n<component name=\"R1\" kind=\"Q\"/>\r\n</document>\r\n</bondgraph>",
        "crlf.bgm");
    FAIL() << "accepted";
  } catch (const ModelError& e) {
    EXPECT_EQ(e.line(), 5);
  }
}

TEST(ModelIo, DeepNestingIsRefusedWithoutACrash) {
  std::string open, close;
  for (int i = 0; i < 200; ++i) {
    open += "<component name=\"W" + std::to_string(i) + "\" kind=\"word\"><document>";
    close += "</document></component>";
  }
  const std::string text = "<bondgraph version=\"1\" name=\"deep\"><document>" + open + close +
                           "</document></bondgraph>";
  try {
    readModelString(text, "deep.bgm");
    FAIL() << "accepted";
  } catch (const ModelError& e) {
    EXPECT_EQ(e.message(), "word models are nested more than 64 levels deep");
    EXPECT_EQ(e.element(), "<document>");
  }
}

}  // namespace
}  // namespace bondsim::bondgraph
