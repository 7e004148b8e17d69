// size report, trivial-equation elimination, names and Jacobians of compiled models
#include <gtest/gtest.h>

#include <bondsim/dae/model_dae.h>

#include <cmath>

#include "compiler_run_helpers.h"
#include "compiler_test_models.h"

namespace bondsim::dae::test {
namespace {

std::vector<bondgraph::Model> allModels() {
  std::vector<bondgraph::Model> models;
  models.push_back(seriesRlc(2.0, 0.5, 0.2, 0.05));
  models.push_back(massSpringDamper(2.0, 50.0, 1.2, 0.1));
  models.push_back(dcMotorGearLoad(12, 2, 0.5, 0.01, 0.002, 0.25, 0.4, 0.05));
  models.push_back(vectorRc("Cbig/2"));
  models.push_back(rotatingSawtooth(2.0));
  return models;
}

CompileOptions withoutElimination() {
  CompileOptions o;
  o.eliminateTrivialEquations = false;
  o.partitionOutputs = false;
  return o;
}

TEST(CompilerStructure, SizeReportCountsDifferentialAndAlgebraicEquations) {
  const CompiledModel full = compileModel(seriesRlc(2.0, 0.5, 0.2, 0.05), withoutElimination());
  // 5 bonds (e, f), the junction's common flow, 2 states and their 2 rates
  EXPECT_EQ(full.sizeReport(), "2 differential + 11 algebraic equations");
  EXPECT_EQ(full.size(), 13u);
  const CompiledModel reduced = compileModel(seriesRlc(2.0, 0.5, 0.2, 0.05));
  EXPECT_EQ(reduced.sizeReport(), "2 differential + 0 algebraic equations");
  const ModelInfo info = reduced.info();
  EXPECT_EQ(info.flatSizeReport, "2 differential + 11 algebraic equations");
  EXPECT_EQ(info.equationsBeforeElimination, 13u);
  EXPECT_EQ(info.eliminatedVariables, 11u);
  ASSERT_EQ(info.states.size(), 2u);
  EXPECT_EQ(info.states[0].name, "Ind.p");
  EXPECT_EQ(info.states[1].name, "Cap.q");
  EXPECT_EQ(info.outputs, (std::vector<std::string>{"q", "i"}));
  ASSERT_EQ(info.parameters.size(), 4u);
  EXPECT_EQ(info.parameters[0].name, "V");
  EXPECT_EQ(info.parameters[0].value, 2.0);
  EXPECT_EQ(info.parameters[0].units, "V");
}

TEST(CompilerStructure, DcMotorKeepsOnlyTheGearConstraint) {
  const CompiledModel model =
      compileModel(dcMotorGearLoad(12, 2, 0.5, 0.01, 0.002, 0.25, 0.4, 0.05));
  // the gear ties the rotor to the load (index 2): the gear's flow relation is differentiated
  // and the rotor's momentum, in derivative causality, follows the load's
  EXPECT_EQ(model.sizeReport(), "1 differential + 5 algebraic equations");
  EXPECT_EQ(model.info().flatSizeReport, "2 differential + 25 algebraic equations");
  EXPECT_EQ(model.info().structuralIndex, 2u);
  EXPECT_EQ(model.info().dummyDerivatives, (std::vector<std::string>{"Rotor.p"}));
  EXPECT_EQ(model.info().derivativeCausality, (std::vector<std::string>{"Rotor"}));
}

TEST(CompilerStructure, EliminationOnAndOffGiveTheSameResults) {
  for (const auto& model : allModels()) {
    SolverOptions options = tightOptions(1.0, 0.1);
    options.suppressAlgebraicErrorTest = true;
    const Trace on = runModel(model, options);
    const Trace off = runModel(model, options, withoutElimination());
    EXPECT_LT(compileModel(model).size(), compileModel(model, withoutElimination()).size())
        << model.name;
    expectSameOutputs(on, off, model.name);
  }
}

TEST(CompilerStructure, AnalyticJacobianMatchesFiniteDifferencesOnEveryModel) {
  for (const auto& model : allModels()) {
    for (const CompileOptions& options : {CompileOptions{}, withoutElimination()}) {
      const CompiledModel compiled = compileModel(model, options);
      EXPECT_EQ(jacobianMismatches(compiled, 0.0), "") << model.name;
      EXPECT_EQ(jacobianMismatches(compiled, 0.3), "") << model.name;
    }
  }
}

TEST(CompilerStructure, TimeVaryingModulusKeepsTheTransformerAndItsJacobian) {
  bondgraph::Model motor = dcMotorGearLoad(12, 2, 0.5, 0.01, 0.002, 0.25, 0.4, 0.05);
  motor.root.components[7].properties[0].value = "n*(1 + 0.1*sin(t))";
  const CompiledModel model = compileModel(motor);
  EXPECT_EQ(jacobianMismatches(model, 0.1), "");
  EXPECT_EQ(jacobianMismatches(model, 0.7), "");
}

TEST(CompilerStructure, PatternIsFixedAndDifferentialMaskLeadsWithStates) {
  const CompiledModel model =
      compileModel(dcMotorGearLoad(12, 2, 0.5, 0.01, 0.002, 0.25, 0.4, 0.05));
  ModelDae system(model);
  EXPECT_EQ(&system.jacobianPattern(), &system.jacobianPattern());
  EXPECT_EQ(system.jacobianPattern().nonZeros(), model.info().jacobianNonZeros);
  const std::vector<bool> mask = system.differentialMask();
  EXPECT_EQ(mask, (std::vector<bool>{true, false, false, false, false, false}));
  EXPECT_EQ(system.unknownName(0), "Load.p");
  EXPECT_EQ(model.unknownComponent(0), "Load");
  EXPECT_EQ(system.equationName(0), "Load: rate of p");
}

TEST(CompilerStructure, DisplayChannelsAreNamedByDisplayAndPort) {
  const CompiledModel model = compileModel(rotatingSawtooth(2.0));
  EXPECT_EQ(model.channelNames(), (std::vector<std::string>{"Plot.s", "Plot.area"}));
  const Trace trace = runModel(rotatingSawtooth(2.0), tightOptions(1.0, 0.5));
  ASSERT_EQ(trace.channels.size(), 3u);
  EXPECT_DOUBLE_EQ(trace.channels[1][0], trace.outputs[1][0]);  // Plot.s is Switch.s
  EXPECT_DOUBLE_EQ(trace.channels[1][1], trace.outputs[1][1]);  // Plot.area is Area.y
}

}  // namespace
}  // namespace bondsim::dae::test
