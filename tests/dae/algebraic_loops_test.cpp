// algebraic loops: the blocks of equations the causal assignment cannot order, found on the
// flat system and reported by ModelInfo (and so by `bondsim-cli info` and the Build report)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "compiler_run_helpers.h"
#include "compiler_test_models.h"

namespace bondsim::dae::test {
namespace {

using bondgraph::ElementKind;
using bondgraph::Model;
using bondgraph::PowerDirection;

// SE U on a 1-junction with R1, on to a 0-junction with R2 and R3 in parallel: no source or
// storage decides the resistors' causality, so the current is solved from one loop through
// R1, J1, J0, R2 and R3 (Karnopp's resistive field). A separate SE - R - C branch gives IDA a
// state. With `withCapacitor` a C on J0 imposes the effort there and breaks the loop.
Model resistiveLoop(bool withCapacitor) {
  Model m;
  m.name = "resistive_loop";
  auto& d = m.root;
  d.parameters = {parameter("U", "10", "V"), parameter("R1", "2", "Ohm"),
                  parameter("R2", "3", "Ohm"), parameter("R3", "6", "Ohm")};
  d.components.push_back(element("Source", ElementKind::SE, {{"e", "U"}}));
  std::vector<bondgraph::Port> j1{powerPort("in", PowerDirection::In),
                                  powerPort("r", PowerDirection::Out),
                                  powerPort("z", PowerDirection::Out)};
  d.components.push_back(withPorts("J1", ElementKind::OneJunction, j1));
  d.components.push_back(element("R1", ElementKind::R, {{"e", "R1*f"}}));
  std::vector<bondgraph::Port> j0{powerPort("in", PowerDirection::In),
                                  powerPort("a", PowerDirection::Out),
                                  powerPort("b", PowerDirection::Out)};
  if (withCapacitor) j0.push_back(powerPort("c", PowerDirection::Out));
  d.components.push_back(withPorts("J0", ElementKind::ZeroJunction, j0));
  d.components.push_back(element("R2", ElementKind::R, {{"e", "R2*f"}}));
  d.components.push_back(element("R3", ElementKind::R, {{"e", "R3*f"}}));
  bond(d, at("Source", "p"), at("J1", "in"));
  bond(d, at("J1", "r"), at("R1", "p"));
  bond(d, at("J1", "z"), at("J0", "in"));
  bond(d, at("J0", "a"), at("R2", "p"));
  bond(d, at("J0", "b"), at("R3", "p"));
  if (withCapacitor) {
    d.components.push_back(element("C", ElementKind::C, {{"e", "q/0.5"}}));
    bond(d, at("J0", "c"), at("C", "p"));
  }
  // the branch with a state
  d.components.push_back(element("Feed", ElementKind::SE, {{"e", "U"}}));
  d.components.push_back(
      withPorts("JB", ElementKind::OneJunction,
                {powerPort("in", PowerDirection::In), powerPort("r", PowerDirection::Out),
                 powerPort("c", PowerDirection::Out)}));
  d.components.push_back(element("RB", ElementKind::R, {{"e", "1*f"}}));
  d.components.push_back(element("CB", ElementKind::C, {{"e", "q/1"}}));
  bond(d, at("Feed", "p"), at("JB", "in"));
  bond(d, at("JB", "r"), at("RB", "p"));
  bond(d, at("JB", "c"), at("CB", "p"));
  m.outputs = {{"i", "R1.f", 0, ""}, {"i2", "R2.f", 0, ""}};
  return m;
}

TEST(AlgebraicLoops, AResistiveFieldIsOneLoopNamingItsComponents) {
  const ModelInfo info = compileModel(resistiveLoop(false)).info();
  ASSERT_EQ(info.algebraicLoops.size(), 1u);
  std::vector<std::string> components = info.algebraicLoops[0].components;
  std::sort(components.begin(), components.end());
  EXPECT_EQ(components, (std::vector<std::string>{"J0", "J1", "R1", "R2", "R3"}));
  // the unknowns of the loop belong to those components' bonds, at least one per resistor
  for (const char* r : {"R1.", "R2.", "R3."}) {
    EXPECT_TRUE(std::any_of(info.algebraicLoops[0].unknowns.begin(),
                            info.algebraicLoops[0].unknowns.end(),
                            [&](const std::string& u) { return u.rfind(r, 0) == 0; }))
        << r;
  }
}

TEST(AlgebraicLoops, TheLoopIsSolvedToTheClosedForm) {
  // i = U / (R1 + R2 R3 / (R2 + R3)) = 10 / (2 + 2) = 2.5 A; R2 takes 2/3 of it
  const Trace trace = runModel(resistiveLoop(false), tightOptions(1.0, 0.25));
  ASSERT_FALSE(trace.outputs.empty());
  for (const auto& row : trace.outputs) {
    EXPECT_NEAR(row[0], 2.5, 1e-9);
    EXPECT_NEAR(row[1], 2.5 * 2.0 / 3.0, 1e-9);
  }
}

TEST(AlgebraicLoops, AStorageThatImposesTheEffortBreaksTheLoop) {
  EXPECT_TRUE(compileModel(resistiveLoop(true)).info().algebraicLoops.empty());
  // a flow imposed on two resistors in parallel still leaves them a loop of their own
  Model parallel = resistiveLoop(false);
  parallel.root.components[0] = element("Source", ElementKind::SF, {{"f", "1"}});
  const ModelInfo info = compileModel(parallel).info();
  ASSERT_EQ(info.algebraicLoops.size(), 1u);
  std::vector<std::string> components = info.algebraicLoops[0].components;
  std::sort(components.begin(), components.end());
  EXPECT_EQ(components, (std::vector<std::string>{"J0", "R2", "R3"}));
  // integral causality everywhere: no loops in the textbook examples either
  EXPECT_TRUE(compileModel(seriesRlc(2.0, 0.5, 0.2, 0.05)).info().algebraicLoops.empty());
  EXPECT_TRUE(compileModel(massSpringDamper(2.0, 50.0, 1.2, 0.1)).info().algebraicLoops.empty());
}

}  // namespace
}  // namespace bondsim::dae::test
