// every malformed fixture fails with its exact message naming file, line and element
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>

#include "bondsim/bondgraph/model_io.h"

namespace bondsim::bondgraph {
namespace {

namespace fs = std::filesystem;

struct Malformed {
  const char* file;     // under tests/bondgraph/data
  int line;             // 1-based line of the offending element
  const char* element;  // the element as named in the message ("" for XML syntax errors)
  const char* message;  // the message after "file:line: element: "
};

const Malformed kCases[] = {
    {"malformed_error_control.bgm", 8, "<property name=\"error-control\">",
     "property 'error-control' is 'maybe': write on or off"},
    {"malformed_bad_kind.bgm", 5, "<component name=\"R1\">", "unknown kind 'Q'"},
    // the same mistake in a file whose lines end with a lone CR (old Mac style)
    {"malformed_cr_line_ends.bgm", 5, "<component name=\"R1\">", "unknown kind 'Q'"},
    {"malformed_duplicate_attribute.bgm", 5, "<component name=\"R1\">",
     "duplicate attribute 'kind'"},
    {"malformed_double_bom.bgm", 1, "", "the text starts with two byte order marks"},
    {"malformed_bad_number.bgm", 4, "<component name=\"U\">", "attribute 'x': bad number '1,5'"},
    {"malformed_bond_for_signals.bgm", 6, "<bond from=\"A.y\" to=\"G.u\">",
     "'A.y' and 'G.u' are signal ports: join them with <signal>, not <bond>"},
    {"malformed_dimension_mismatch.bgm", 10, "<bond from=\"J.a\" to=\"W.drive\">",
     "cannot connect 'J.a' and 'W.drive': 'J.a' carries 1 and 'W.drive' carries 2 bonds"},
    {"malformed_direction_clash.bgm", 8, "<bond from=\"C1.p\" to=\"J.a\">",
     "power directions clash: a bond runs from an 'out' port to an 'in' port, but 'C1.p' is 'in' "
     "and 'J.a' is 'in'"},
    {"malformed_direction_on_signal.bgm", 5, "<port name=\"u\">",
     "attribute 'direction' applies to power ports only"},
    {"malformed_document_port_direction.bgc", 7, "<bond from=\"drive\" to=\"C1.p\">",
     "power directions clash: a bond runs from an 'out' port to an 'in' port, but 'drive' is 'in' "
     "inside its document and 'C1.p' is 'in'"},
    {"malformed_document_port_mismatch.bgc", 5, "<port name=\"drive\">",
     "document port 'drive' is power in of dimension 3 but the port of library component 'Bad' is "
     "power in of dimension 2"},
    {"malformed_duplicate_component.bgm", 6, "<component name=\"U\">",
     "duplicate component name 'U' (first on line 4)"},
    {"malformed_duplicate_output.bgm", 5, "<output name=\"x\">",
     "duplicate output name 'x' (first on line 4)"},
    {"malformed_dimension_over_limit.bgm", 5, "<port name=\"a\">",
     "dimension 2000000 is over the limit of 1000000"},
    {"malformed_dimension_zero.bgm", 5, "<port name=\"a\">", "dimension must be at least 1, not 0"},
    {"malformed_duplicate_port.bgm", 6, "<port name=\"a\">",
     "duplicate port name 'a' (first on line 5)"},
    {"malformed_end_point_syntax.bgm", 6, "<bond from=\"U.p[-1]\" to=\"C1.p\">",
     "bad end point 'U.p[-1]': expected Comp.port, Comp.port[i], port or port[i]"},
    {"malformed_expression.bgm", 6, "<property name=\"e\">",
     "column 7: expected ')' to close '(' at column 3"},
    {"malformed_fixed_port_kind.bgm", 5, "<port name=\"p\">",
     "a 'SE' has fixed ports and may declare only signal inputs (component 'U')"},
    {"malformed_modulation_port_name.bgm", 5, "<port name=\"2\">",
     "signal input '2' is named like the fixed port of a 'TF'"},
    {"malformed_index_range.bgm", 15, "<bond from=\"U.p\" to=\"W.drive[2]\">",
     "index 2 is out of range: port 'W.drive' has dimension 2 (indices 0 to 1)"},
    {"malformed_inline_port_unmirrored.bgm", 4, "<component name=\"W\">",
     "port 'p' of word model 'W' has no document port inside"},
    {"malformed_junction_signal_input.bgm", 5, "<port name=\"u\">",
     "a '0' junction has power ports and signal outputs only"},
    {"malformed_missing_attribute.bgm", 3, "<parameter name=\"m\">", "missing attribute 'value'"},
    {"malformed_missing_document.bgm", 2, "<bondgraph name=\"bad\">", "missing <document>"},
    {"malformed_missing_document_port.bgc", 2, "<component-definition name=\"Bad\">",
     "port 'v' of library component 'Bad' has no document port inside"},
    {"malformed_out_of_order.bgm", 4, "<run>",
     "<run> must come before <parameter> inside <bondgraph>"},
    {"malformed_output_to_output.bgm", 6, "<signal from=\"A.y\" to=\"B.y\">",
     "cannot connect signal output port 'A.y' to signal output port 'B.y': a signal line runs from "
     "an output to an input"},
    {"malformed_parameter_expression.bgm", 3, "<parameter name=\"m\">",
     "column 4: expected an expression but found end of input"},
    {"malformed_power_to_signal.bgm", 6, "<bond from=\"U.p\" to=\"G.u\">",
     "cannot connect power port 'U.p' to signal input port 'G.u': bonds join power ports only"},
    {"malformed_r_both_relations.bgm", 6, "<property name=\"f\">",
     "an 'R' takes 'e' or 'f', not both"},
    {"malformed_ref_on_element.bgm", 4, "<component name=\"C1\">",
     "only a word model may have 'ref'"},
    {"malformed_root.bgc", 2, "<bondgraph name=\"Wrong\">",
     "expected root element <component-definition>"},
    {"malformed_rotation.bgm", 4, "<component name=\"U\">",
     "rotation must be 0, 90, 180 or 270, not 45"},
    {"malformed_signal_for_bond.bgm", 6, "<signal from=\"U.p\" to=\"C1.p\">",
     "'U.p' and 'C1.p' are power ports: join them with <bond>, not <signal>"},
    {"malformed_summator_signs.bgm", 8, "<property name=\"signs\">",
     "signs '+-+' has 3 signs but the summator has 2 inputs"},
    {"malformed_text_in_document.bgm", 3, "<document>", "unexpected text inside <document>"},
    {"malformed_top_document_port.bgm", 4, "<port name=\"p\">", "the top document has no ports"},
    {"malformed_unknown_attribute.bgm", 4, "<component name=\"U\">", "unknown attribute 'colour'"},
    {"malformed_unknown_component.bgm", 5, "<bond from=\"U.p\" to=\"C9.p\">",
     "no component named 'C9' in this document"},
    {"malformed_unknown_element.bgm", 5, "<wire from=\"U.p\" to=\"J.a\">",
     "unknown element <wire> inside <document>"},
    {"malformed_unknown_port.bgm", 6, "<bond from=\"U.q\" to=\"C1.p\">",
     "component 'U' has no port 'q' (its ports: p)"},
    {"malformed_trace_colour.bgm", 8, "<property name=\"trace-colour\">",
     "property 'trace-colour' names 'er', which is not a scalar input of ipc block 'Pipe' (it has "
     "'X', 'err')"},
    {"malformed_trace_range.bgm", 10, "<property name=\"trace-range\">",
     "property 'trace-range' is '0,05 0,1': write two numbers MIN MAX with MIN < MAX, e.g. '0 "
     "0.05'"},
    {"malformed_unknown_property.bgm", 6, "<property name=\"m\">",
     "a 'C' has no property 'm' (it has 'e', 'q0', 'rtol', 'atol', 'e_start', 'f_start')"},
    {"malformed_version.bgm", 2, "<bondgraph name=\"future\">",
     "unsupported version '2' (expected '1')"},
    {"malformed_word_both.bgm", 4, "<component name=\"W\">",
     "a word model has either 'ref' or an inline <document>, not both"},
    {"malformed_word_neither.bgm", 4, "<component name=\"W\">",
     "a word model needs 'ref' or an inline <document>"},
    {"malformed_xml.bgm", 5, "", "malformed XML: Start-end tags mismatch"},
};

class MalformedFile : public ::testing::TestWithParam<Malformed> {};

TEST_P(MalformedFile, FailsWithItsExactMessage) {
  const Malformed& c = GetParam();
  const fs::path file = fs::path(BONDSIM_SOURCE_DIR) / "tests/bondgraph/data" / c.file;
  ASSERT_TRUE(fs::is_regular_file(file)) << file;
  try {
    if (file.extension() == ".bgc") {
      readComponentFile(file);
    } else {
      readModelFile(file);
    }
    FAIL() << c.file << " was accepted";
  } catch (const ModelError& e) {
    EXPECT_EQ(e.file(), file.string());
    EXPECT_EQ(e.line(), c.line);
    EXPECT_EQ(e.element(), c.element);
    EXPECT_EQ(e.message(), c.message);
    const std::string element = std::string(c.element).empty() ? "" : std::string(c.element) + ": ";
    EXPECT_EQ(std::string(e.what()),
              file.string() + ":" + std::to_string(c.line) + ": " + element + c.message);
  }
}

std::string caseName(const ::testing::TestParamInfo<Malformed>& info) {
  std::string name = info.param.file;
  for (char& ch : name) {
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(Fixtures, MalformedFile, ::testing::ValuesIn(kCases), caseName);

TEST(MalformedFile, AnEndlessFileIsRefusedAtTheSizeLimit) {
  // /dev/zero never ends: the read stops at the limit instead of filling the memory
  try {
    readModelFile("/dev/zero");
    FAIL() << "/dev/zero was accepted";
  } catch (const ModelError& e) {
    EXPECT_EQ(std::string(e.what()),
              "/dev/zero:0: the file is larger than the limit of 67108864 bytes");
  }
}

TEST(MalformedFile, EveryFixtureIsInTheTable) {
  int fixtures = 0;
  for (const auto& entry :
       fs::directory_iterator(fs::path(BONDSIM_SOURCE_DIR) / "tests/bondgraph/data")) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("malformed_", 0) != 0) continue;
    ++fixtures;
    const bool listed = std::any_of(std::begin(kCases), std::end(kCases),
                                    [&](const Malformed& c) { return name == c.file; });
    EXPECT_TRUE(listed) << name << " has no expected message";
  }
  EXPECT_GE(fixtures, 15);
}

TEST(MalformedFile, AMissingFileIsReported) {
  try {
    readModelFile("/nonexistent/model.bgm");
    FAIL() << "a missing file was read";
  } catch (const ModelError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/model.bgm:0: cannot open the file");
  }
}

}  // namespace
}  // namespace bondsim::bondgraph
