// signal blocks: differentiator (index 2), summator signs, ipc slots, channel names
#include <gtest/gtest.h>

#include <bondsim/bondgraph/model_error.h>
#include <bondsim/dae/model_dae.h>

#include <cmath>

#include "compiler_run_helpers.h"
#include "compiler_test_models.h"

namespace bondsim::dae::test {
namespace {

using bondgraph::ElementKind;
using bondgraph::PortKind;

TEST(CompilerSignals, DifferentiatorOfASineIsACosine) {
  bondgraph::Model m;
  m.name = "derivative";
  auto& d = m.root;
  d.components.push_back(element("Wave", ElementKind::Input, {{"y", "sin(2*t)"}}));
  d.components.push_back(element("Rate", ElementKind::Differentiator));
  d.components.push_back(
      withPorts("Plot", ElementKind::XTPlot, {signalPort("v", PortKind::SignalIn)}));
  signal(d, at("Wave", "y"), at("Rate", "u"));
  signal(d, at("Rate", "y"), at("Plot", "v"));
  m.outputs = {{"rate", "Rate.y", 0, ""}};
  // index reduction makes y = du/dt an ordinary algebraic unknown (no index-2 helper state)
  const SolverOptions options = tightOptions(2.0, 0.1);
  CompileOptions full;
  full.eliminateTrivialEquations = false;
  for (const CompileOptions& compile : {CompileOptions{}, full}) {
    const Trace trace = runModel(m, options, compile);
    ASSERT_EQ(trace.time.size(), 21u);
    for (std::size_t i = 0; i < trace.time.size(); ++i) {
      EXPECT_NEAR(trace.outputs[i][0], 2 * std::cos(2 * trace.time[i]), 1e-7) << trace.time[i];
    }
    EXPECT_EQ(jacobianMismatches(compileModel(m, compile), 0.2), "");
  }
}

TEST(CompilerSignals, PurelyAlgebraicSystemStartsWithConsistentRates) {
  // without elimination y = sin(2t) stays an algebraic unknown; its start rate must be 2, not 0
  bondgraph::Model m;
  m.name = "algebraic";
  m.root.components.push_back(element("Wave", ElementKind::Input, {{"y", "sin(2*t)"}}));
  m.root.components.push_back(
      withPorts("Plot", ElementKind::XTPlot, {signalPort("v", PortKind::SignalIn)}));
  signal(m.root, at("Wave", "y"), at("Plot", "v"));
  CompileOptions full;
  full.eliminateTrivialEquations = false;
  full.partitionOutputs = false;
  const CompiledModel model = compileModel(m, full);
  ModelDae system(model);
  std::vector<double> w(1), wdot(1);
  system.initialValues(w, wdot);
  EXPECT_NEAR(wdot[0], 2.0, 1e-8);
  const Trace trace = runModel(m, tightOptions(1.0, 0.1), full);
  EXPECT_NEAR(trace.channels.back()[0], std::sin(2.0), 1e-7);
}

TEST(CompilerSignals, SummatorSignsAndVectorFunctionOutputs) {
  bondgraph::Model m;
  m.name = "sum";
  auto& d = m.root;
  d.components.push_back(withPorts("Pair", ElementKind::Function,
                                   {signalPort("o", PortKind::SignalOut, 2)},
                                   {{"o.0", "3*t"}, {"o.1", "t^2"}}));
  d.components.push_back(
      withPorts("Sum", ElementKind::Summator,
                {signalPort("a", PortKind::SignalIn), signalPort("b", PortKind::SignalIn),
                 signalPort("y", PortKind::SignalOut)},
                {{"signs", "+-"}}));
  d.components.push_back(
      withPorts("Show", ElementKind::XYPlot, {signalPort("x", PortKind::SignalIn)}));
  signal(d, at("Pair", "o", 0), at("Sum", "a"));
  signal(d, at("Pair", "o", 1), at("Sum", "b"));
  signal(d, at("Sum", "y"), at("Show", "x"));
  const Trace trace = runModel(m, tightOptions(1.0, 0.5));
  ASSERT_EQ(trace.channels.size(), 3u);
  EXPECT_NEAR(trace.channels[1][0], 1.5 - 0.25, 1e-12);
  EXPECT_NEAR(trace.channels[2][0], 3.0 - 1.0, 1e-12);
}

TEST(CompilerSignals, IpcOutputsAreHeldSlotsAndInputsAreChannels) {
  bondgraph::Model m;
  m.name = "pipe";
  auto& d = m.root;
  d.components.push_back(element("Clock", ElementKind::Input, {{"y", "t"}}));
  d.components.push_back(
      withPorts("Pipe", ElementKind::Ipc,
                {signalPort("x", PortKind::SignalIn), signalPort("reply", PortKind::SignalOut)}));
  d.components.push_back(element("Sum", ElementKind::Integrator));
  d.components.push_back(
      withPorts("Plot", ElementKind::XTPlot, {signalPort("x", PortKind::SignalIn)}));
  signal(d, at("Clock", "y"), at("Pipe", "x"));
  signal(d, at("Pipe", "reply"), at("Sum", "u"));
  signal(d, at("Sum", "y"), at("Plot", "x"));
  const CompiledModel model = compileModel(m);
  EXPECT_EQ(model.channelNames(), (std::vector<std::string>{"Pipe.x", "Plot.x"}));
  ModelDae system(model);
  ASSERT_EQ(system.externalInputCount(), 1u);
  EXPECT_EQ(system.externalInputName(0), "ipc:Pipe.reply");
  std::vector<double> w(system.size()), wdot(system.size()), r(system.size());
  system.initialValues(w, wdot);
  system.residual(0.0, w, wdot, r);
  EXPECT_EQ(r[0], 0.0);  // Sum.y' = reply = 0 until the viewer answers
  system.setExternalInput(0, 2.5);
  system.residual(0.0, w, wdot, r);
  EXPECT_EQ(r[0], -2.5);
  EXPECT_THROW(system.setExternalInput(1, 0.0), std::out_of_range);
}

TEST(CompilerSignals, SignalsPassThroughWordModelPorts) {
  // Ctrl (inline): u -> Gain (k = gain, default 2, overridden to 3 outside) -> y
  auto inner = std::make_unique<bondgraph::Document>();
  inner->parameters = {parameter("gain", "2")};
  inner->ports = {{signalPort("u", PortKind::SignalIn), {}},
                  {signalPort("y", PortKind::SignalOut), {}}};
  inner->components.push_back(element("Amp", ElementKind::Gain, {{"k", "gain"}}));
  signal(*inner, at("", "u"), at("Amp", "u"));
  signal(*inner, at("Amp", "y"), at("", "y"));
  bondgraph::Component ctrl;
  ctrl.name = "Ctrl";
  ctrl.kind = ElementKind::Word;
  ctrl.ports = {signalPort("u", PortKind::SignalIn), signalPort("y", PortKind::SignalOut)};
  ctrl.parameters = {parameter("gain", "3")};
  ctrl.document = std::move(inner);
  bondgraph::Model m;
  m.name = "word-signals";
  m.root.components.push_back(element("Ramp", ElementKind::Input, {{"y", "t"}}));
  m.root.components.push_back(std::move(ctrl));
  m.root.components.push_back(
      withPorts("Plot", ElementKind::XTPlot, {signalPort("x", PortKind::SignalIn)}));
  signal(m.root, at("Ramp", "y"), at("Ctrl", "u"));
  signal(m.root, at("Ctrl", "y"), at("Plot", "x"));
  m.outputs = {{"out", "Ctrl.y", 0, ""}, {"in", "Ctrl.Amp.u", 0, ""}};
  const Trace trace = runModel(m, tightOptions(2.0, 1.0));
  EXPECT_NEAR(trace.outputs.back()[0], 6.0, 1e-12);
  EXPECT_NEAR(trace.outputs.back()[1], 2.0, 1e-12);
  EXPECT_NEAR(trace.channels.back()[0], 6.0, 1e-12);
  // an inside end left open is named as such
  m.root.components[1].document->signals.pop_back();
  try {
    compileModel(m);
    FAIL() << "no error";
  } catch (const bondgraph::ModelError& e) {
    EXPECT_EQ(e.element(), "<component name=\"Ctrl\">");
    EXPECT_EQ(e.message(), "port 'y' element 0 is not connected inside");
  }
}

TEST(CompilerSignals, ClashingChannelNamesBecomeHierarchical) {
  // two word models, each with a display called Plot on port x
  bondgraph::Model m;
  m.name = "clash";
  for (const char* name : {"Left", "Right"}) {
    auto doc = std::make_unique<bondgraph::Document>();
    doc->components.push_back(element("Clock", ElementKind::Input, {{"y", "t"}}));
    doc->components.push_back(
        withPorts("Plot", ElementKind::XTPlot, {signalPort("x", PortKind::SignalIn)}));
    signal(*doc, at("Clock", "y"), at("Plot", "x"));
    bondgraph::Component word;
    word.name = name;
    word.kind = ElementKind::Word;
    word.document = std::move(doc);
    m.root.components.push_back(std::move(word));
  }
  EXPECT_EQ(compileModel(m).channelNames(),
            (std::vector<std::string>{"Left.Plot.x", "Right.Plot.x"}));
}

}  // namespace
}  // namespace bondsim::dae::test
