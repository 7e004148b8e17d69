// the ipc block's trace colour channel: read, written back unchanged, and checked
#include "bondsim/bondgraph/trace_colour.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "bondsim/bondgraph/model_compare.h"
#include "bondsim/bondgraph/model_io.h"

namespace bondsim::bondgraph {
namespace {

const char* const kModel = R"(<?xml version="1.0" encoding="UTF-8"?>
<bondgraph version="1" name="traced">
  <document>
    <component name="Pipe" kind="ipc">
      <port name="X" kind="in"/>
      <port name="err" kind="in"/>
      <property name="joints" value="Robotino/X"/>
      <property name="trace-colour" value="err"/>
      <property name="trace-units" value="m"/>
      <property name="trace-range" value="0 0.025"/>
    </component>
  </document>
</bondgraph>
)";

TEST(TraceColour, ReadsTheChannelUnitsAndRange) {
  const Model model = readModelString(kModel, "traced.bgm");
  const auto colour = traceColourOf(*model.root.component("Pipe"));
  ASSERT_TRUE(colour.has_value());
  EXPECT_EQ(colour->input, "err");
  EXPECT_EQ(colour->units, "m");
  EXPECT_EQ(colour->min, 0.0);
  EXPECT_EQ(colour->max, 0.025);
}

TEST(TraceColour, RoundTripsThroughTheWriter) {
  const Model model = readModelString(kModel, "traced.bgm");
  const std::string text = writeModelString(model);
  EXPECT_NE(text.find("<property name=\"trace-colour\" value=\"err\"/>"), std::string::npos);
  EXPECT_NE(text.find("<property name=\"trace-range\" value=\"0 0.025\"/>"), std::string::npos);
  const Model again = readModelString(text, "again.bgm");
  EXPECT_EQ(modelDifference(model, again), "");
  EXPECT_EQ(writeModelString(again), text);
}

TEST(TraceColour, WithoutTheAttributeThereIsNoChannel) {
  Component ipc;
  ipc.kind = ElementKind::Ipc;
  ipc.name = "Pipe";
  EXPECT_FALSE(traceColourOf(ipc).has_value());
}

TEST(TraceColour, UnitsWithoutAChannelAreRefused) {
  Component ipc;
  ipc.kind = ElementKind::Ipc;
  ipc.name = "Pipe";
  ipc.properties.push_back({"trace-units", "m"});
  try {
    (void)traceColourOf(ipc);
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "property 'trace-units' needs a 'trace-colour' naming the input it describes");
  }
}

TEST(TraceColour, AnEmptyRangeIsRefusedWithItsLine) {
  std::string text = kModel;
  text.replace(text.find("0 0.025"), 7, "0.1 0.1");
  try {
    (void)readModelString(text, "flat.bgm");
    FAIL() << "accepted";
  } catch (const ModelError& e) {
    EXPECT_STREQ(e.what(),
                 "flat.bgm:10: <property name=\"trace-range\">: property 'trace-range' is '0.1 "
                 "0.1': write two numbers MIN MAX with MIN < MAX, e.g. '0 0.05'");
  }
}

}  // namespace
}  // namespace bondsim::bondgraph
