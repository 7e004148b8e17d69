// compile errors name the component path, the port, the property or the name
#include <gtest/gtest.h>

#include <bondsim/bondgraph/model_error.h>
#include <bondsim/dae/compiled_model.h>

#include <map>

#include "compiler_test_models.h"

namespace bondsim::dae::test {
namespace {

using bondgraph::ElementKind;
using bondgraph::ModelError;
using bondgraph::PowerDirection;

// the ModelError of compiling `model`, as "element: message"
std::string compileError(const bondgraph::Model& model, const CompileOptions& options = {}) {
  try {
    compileModel(model, options);
  } catch (const ModelError& e) {
    return e.element().empty() ? e.message() : e.element() + ": " + e.message();
  }
  return "no error";
}

TEST(CompilerErrors, UnconnectedPortElementNamesComponentPortAndElement) {
  bondgraph::Model rlc = seriesRlc(1, 1, 1, 1);
  rlc.root.bonds.pop_back();
  EXPECT_EQ(compileError(rlc), "<component name=\"J\">: port 'c' element 0 is not connected");
  bondgraph::Model pair = vectorRc("");
  pair.root.bonds.pop_back();
  EXPECT_EQ(compileError(pair), "<component name=\"U1\">: port 'p' element 0 is not connected");
  pair.root.components.erase(pair.root.components.begin() + 1);
  EXPECT_EQ(compileError(pair), "<component name=\"Pair\">: port 'P' element 1 is not connected");
}

TEST(CompilerErrors, DoubleConnectionIsCounted) {
  bondgraph::Model rlc = seriesRlc(1, 1, 1, 1);
  bond(rlc.root, at("J", "c"), at("Res", "p"));
  EXPECT_EQ(compileError(rlc), "<component name=\"J\">: port 'c' element 0 is connected 2 times");
}

TEST(CompilerErrors, DimensionMismatchThroughAWordModelBoundary) {
  bondgraph::Model outside = vectorRc("");
  outside.root.bonds[0].to.index = -1;  // U0.p (1 bond) to the whole Pair.P (2 bonds)
  EXPECT_EQ(compileError(outside),
            "cannot connect 'U0.p' and 'Pair.P': 'U0.p' carries 1 and 'Pair.P' carries 2 bonds");
  bondgraph::Model inside = vectorRc("");
  auto& cells = inside.root.components[2].document->components[0];
  cells.ports[0].spec.dimension = 3;
  cells.document->ports[0].port.spec.dimension = 3;
  EXPECT_EQ(
      compileError(inside),
      "<component name=\"Pair\">: cannot connect 'P' and 'Cells.Q': 'P' carries 2 and 'Cells.Q' "
      "carries 3 bonds");
}

TEST(CompilerErrors, DuplicateComponentName) {
  bondgraph::Model rlc = seriesRlc(1, 1, 1, 1);
  rlc.root.components[2].name = "Ind";
  EXPECT_EQ(compileError(rlc), "<component name=\"Ind\">: duplicate component name 'Ind'");
}

TEST(CompilerErrors, JunctionSignalNamedLikeItsCommonFlow) {
  bondgraph::Model rlc = seriesRlc(1, 1, 1, 1);
  rlc.root.components[1].ports.push_back(signalPort("f", bondgraph::PortKind::SignalOut));
  rlc.root.components.push_back(
      withPorts("Plot", ElementKind::XTPlot, {signalPort("x", bondgraph::PortKind::SignalIn)}));
  signal(rlc.root, at("J", "f"), at("Plot", "x"));
  EXPECT_EQ(compileError(rlc),
            "<component name=\"J\">: two variables are named 'J.f' (rename a port)");
}

TEST(CompilerErrors, PowerDirectionsClash) {
  bondgraph::Model rlc = seriesRlc(1, 1, 1, 1);
  rlc.root.bonds[1] = {at("Res", "p"), at("J", "r"), {}, 0};
  EXPECT_EQ(compileError(rlc), "power directions clash: bond from 'Res.p' (in) to 'J.r' (out)");
}

bondgraph::Model twoEffortSources() {
  bondgraph::Model m;
  m.name = "two-se";
  auto& d = m.root;
  d.components.push_back(element("Battery", ElementKind::SE, {{"e", "1"}}));
  d.components.push_back(element("Mains", ElementKind::SE, {{"e", "2"}}));
  d.components.push_back(
      withPorts("J", ElementKind::OneJunction,
                {powerPort("a", PowerDirection::In), powerPort("b", PowerDirection::In)}));
  bond(d, at("Battery", "p"), at("J", "a"));
  bond(d, at("Mains", "p"), at("J", "b"));
  return m;
}

TEST(CompilerErrors, TwoEffortSourcesOnAOneJunctionAreStructurallySingular) {
  EXPECT_EQ(
      compileError(twoEffortSources()),
      "structurally singular model; over-determined: the equations Battery: effort source, "
      "Mains: effort source, J: sum of efforts all constrain only Battery.e, Mains.e; "
      "under-determined: Battery.f, Mains.f, J.f are fixed only by J: flow of port a, J: flow of "
      "port b");
}

TEST(CompilerErrors, EffortSourceOnAFixedEffortIsOverDetermined) {
  bondgraph::Model m;
  m.name = "over";
  m.root.components.push_back(element("Src", ElementKind::SE, {{"e", "1"}}));
  m.root.components.push_back(element("Wall", ElementKind::R, {{"e", "5"}}));
  bond(m.root, at("Src", "p"), at("Wall", "p"));
  EXPECT_EQ(compileError(m),
            "structurally singular model; over-determined: the equations Src: effort source, Wall: "
            "resistance all constrain only Src.e; under-determined: Src.f appear in no equation");
}

TEST(CompilerErrors, UnknownNameInAnExpression) {
  bondgraph::Model rlc = seriesRlc(1, 1, 1, 1);
  rlc.root.components[2].properties[0].value = "R*f + zeta";
  EXPECT_EQ(compileError(rlc), "<component name=\"Res\">: property 'e': unknown name 'zeta'");
  bondgraph::Model nested = vectorRc("");
  nested.root.components[2].document->components[0].document->components[2].properties[0].value =
      "q/Cw";
  EXPECT_EQ(compileError(nested),
            "<component name=\"Pair.Cells.C0\">: property 'e': unknown name 'Cw'");
}

TEST(CompilerErrors, ParseErrorGivesPropertyAndColumn) {
  bondgraph::Model rlc = seriesRlc(1, 1, 1, 1);
  rlc.root.components[2].properties[0].value = "R*(f + ";
  const std::string message = compileError(rlc);
  EXPECT_EQ(message.rfind("<component name=\"Res\">: property 'e': column 8: ", 0), 0u) << message;
}

TEST(CompilerErrors, ParameterErrors) {
  bondgraph::Model rlc = seriesRlc(1, 1, 1, 1);
  rlc.root.parameters[0].value = "2*W";
  EXPECT_EQ(compileError(rlc), "parameter 'V': unknown name 'W'");
  rlc.root.parameters[0].value = "V + 1";
  EXPECT_EQ(compileError(rlc), "parameter 'V' depends on itself");
  CompileOptions options;
  options.parameterOverrides = {{"Res.nope", 1.0}};
  EXPECT_EQ(compileError(seriesRlc(1, 1, 1, 1), options), "unknown parameter 'Res.nope' in --set");
}

TEST(CompilerErrors, UnknownNameInAnOutput) {
  bondgraph::Model rlc = seriesRlc(1, 1, 1, 1);
  rlc.outputs.push_back({"bad", "Cap.q + Cap.z", 0, ""});
  EXPECT_EQ(compileError(rlc), "output 'bad': unknown name 'Cap.z'");
}

// a library of definitions built in memory
struct MemoryLibrary {
  std::map<std::string, bondgraph::ComponentDefinition> definitions;
  DefinitionResolver resolver() {
    return [this](const std::string& name,
                  const bondgraph::Component&) -> const bondgraph::ComponentDefinition& {
      return definitions.at(name);
    };
  }
};

bondgraph::Component reference(const std::string& name, const std::string& library) {
  bondgraph::Component c;
  c.name = name;
  c.kind = ElementKind::Word;
  c.reference = library;
  return c;
}

TEST(CompilerErrors, SelfContainingLibraryDefinitionNamesTheChain) {
  MemoryLibrary library;
  library.definitions["Wheel"].name = "Wheel";
  library.definitions["Wheel"].document.components.push_back(reference("Hub", "Axle"));
  library.definitions["Axle"].name = "Axle";
  library.definitions["Axle"].document.components.push_back(reference("Again", "Wheel"));
  bondgraph::Model m;
  m.name = "cyclic";
  m.root.components.push_back(reference("Front", "Wheel"));
  CompileOptions options;
  options.resolver = library.resolver();
  EXPECT_EQ(compileError(m, options),
            "<component name=\"Front.Hub.Again\">: library component 'Wheel' "
            "contains itself: Wheel -> Axle -> Wheel");
}

TEST(CompilerErrors, LibraryReferenceUsesTheDefinitionPorts) {
  // a library RC cell; the instance declares no ports, the definition's are used
  MemoryLibrary library;
  auto& cell = library.definitions["Cell"];
  cell.name = "Cell";
  cell.ports = {powerPort("P", PowerDirection::In)};
  cell.document.ports.push_back({powerPort("P", PowerDirection::In), {}});
  cell.document.parameters = {parameter("Cv", "1")};
  cell.document.components.push_back(element("C", ElementKind::C, {{"e", "q/Cv"}}));
  bond(cell.document, at("", "P"), at("C", "p"));
  bondgraph::Model m;
  m.name = "lib";
  m.root.components.push_back(element("S", ElementKind::SF, {{"f", "1"}}));
  m.root.components.push_back(reference("Store", "Cell"));
  bond(m.root, at("S", "p"), at("Store", "P"));
  CompileOptions options;
  EXPECT_EQ(compileError(m, options), "<component name=\"Store\">: no library to look up 'Cell'");
  options.resolver = library.resolver();
  EXPECT_EQ(compileModel(m, options).info().states.at(0).name, "Store.C.q");
  m.root.components[1].ports = {powerPort("P", PowerDirection::In, 2)};
  EXPECT_EQ(compileError(m, options),
            "<component name=\"Store\">: port 'P' does not match its definition "
            "in 'Cell' (dimension 2 here, 1 there)");
}

}  // namespace
}  // namespace bondsim::dae::test
