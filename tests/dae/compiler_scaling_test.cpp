// the compiler's passes grow linearly with the model: counted in expression nodes walked
// (expr::walkedNodes), never in wall time
#include <gtest/gtest.h>

#include <bondsim/expr/operators.h>
#include <bondsim/expr/substitute.h>

#include <string>
#include <vector>

#include "bondsim/dae/compiled_model.h"
#include "compiler/flat_system.h"
#include "compiler/output_partition.h"
#include "compiler_test_models.h"

namespace bondsim::dae::test {
namespace {

using bondgraph::ElementKind;
using bondgraph::PowerDirection;
using expr::Expr;

std::string indexed(const char* stem, std::size_t i) {
  return stem + std::to_string(i);
}

// nodes of a small tree, shared ones counted each time
long long nodes(const Expr& e) {
  long long count = 1;
  for (const Expr& a : e.args()) count += nodes(a);
  return count;
}

TEST(CompilerScaling, PartitioningAHundredThousandStatesWalksEachEquationAFewTimes) {
  // x_i' = v_i, v_i = x_{i+1} - x_i (both stay with IDA); y_0 = x_0, y_j = y_{j-1} + 1 feed
  // only outputs: a chain peeled from its end, one unknown at a time
  constexpr std::size_t n = 100000, m = 100000;
  std::vector<std::string> names;
  for (std::size_t i = 0; i < n; ++i) names.push_back(indexed("x", i));
  for (std::size_t i = 0; i < n; ++i) names.push_back(indexed("v", i));
  for (std::size_t j = 0; j < m; ++j) names.push_back(indexed("y", j));
  const auto var = [](const std::string& name) { return Expr::variable(name); };
  std::vector<Expr> residuals;
  for (std::size_t i = 0; i < n; ++i) {
    residuals.push_back(var(compiler::derivativeName(names[i])) - var(names[n + i]));
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Expr next = i + 1 < n ? var(names[i + 1]) : Expr::constant(0.0);
    residuals.push_back(var(names[n + i]) + var(names[i]) - next);
  }
  for (std::size_t j = 0; j < m; ++j) {
    const Expr before = j == 0 ? var("x0") : var(names[2 * n + j - 1]) + Expr::constant(1.0);
    residuals.push_back(var(names[2 * n + j]) - before);
  }
  long long size = 0;
  for (const Expr& r : residuals) size += nodes(r);

  const long long before = expr::walkedNodes();
  const compiler::OutputPartition part = compiler::partitionOutputs(names, n, residuals, residuals);
  const long long walked = expr::walkedNodes() - before;

  EXPECT_EQ(part.explicitCount, m);
  for (std::size_t e = 0; e < 2 * n; ++e) ASSERT_TRUE(part.keptEquation[e]) << e;
  for (std::size_t e = 2 * n; e < 2 * n + m; ++e) ASSERT_FALSE(part.keptEquation[e]) << e;
  EXPECT_EQ(expr::freeVariables(part.explicitValues.at(indexed("y", m - 1))),
            std::vector<std::string>{"x0"});
  // the pairing of rates with states alone walked n x n rate equations before
  EXPECT_GT(size, static_cast<long long>(3 * (2 * n + m)));
  EXPECT_LT(walked, 40 * size) << "walked " << walked << " nodes for equations of " << size;
}

// a chain of `cells` masses with drag, joined by spring-dampers (2 states a cell)
bondgraph::Model chain(int cells) {
  bondgraph::Model model;
  model.name = "chain";
  auto& d = model.root;
  d.parameters = {parameter("m", "1.5"), parameter("k", "40"), parameter("b", "0.4")};
  d.components.push_back(element("Drive", ElementKind::SE, {{"e", "sin(t)"}}));
  bondgraph::EndPoint previous = at("Drive", "p");
  for (int i = 0; i < cells; ++i) {
    const std::string s = std::to_string(i);
    d.components.push_back(
        withPorts("M" + s, ElementKind::OneJunction,
                  {powerPort("in", PowerDirection::In), powerPort("inertia", PowerDirection::Out),
                   powerPort("out", PowerDirection::Out)}));
    d.components.push_back(element("I" + s, ElementKind::I, {{"f", "p/m"}}));
    std::vector<bondgraph::Port> ports{powerPort("in", PowerDirection::In),
                                       powerPort("spring", PowerDirection::Out),
                                       powerPort("damper", PowerDirection::Out)};
    if (i + 1 < cells) ports.push_back(powerPort("out", PowerDirection::Out));
    d.components.push_back(withPorts("S" + s, ElementKind::ZeroJunction, ports));
    d.components.push_back(element("K" + s, ElementKind::C, {{"e", "k*q"}}));
    d.components.push_back(element("B" + s, ElementKind::R, {{"e", "b*f"}}));
    bond(d, previous, at("M" + s, "in"));
    bond(d, at("M" + s, "inertia"), at("I" + s, "p"));
    bond(d, at("M" + s, "out"), at("S" + s, "in"));
    bond(d, at("S" + s, "spring"), at("K" + s, "p"));
    bond(d, at("S" + s, "damper"), at("B" + s, "p"));
    previous = at("S" + s, "out");
  }
  model.outputs = {{"x0", "K0.q", 0}};
  return model;
}

long long walkedCompiling(int cells, std::size_t& states) {
  const bondgraph::Model model = chain(cells);
  const long long before = expr::walkedNodes();
  states = compileModel(model).size();
  return expr::walkedNodes() - before;
}

TEST(CompilerScaling, CompilingAFourTimesLongerChainWalksAboutFourTimesAsMuch) {
  std::size_t small = 0, large = 0;
  const long long a = walkedCompiling(250, small);
  const long long b = walkedCompiling(1000, large);
  EXPECT_EQ(small, 500u);
  EXPECT_EQ(large, 2000u);
  // linear passes: 4x (a quadratic one would make it 16x)
  EXPECT_LT(static_cast<double>(b), 5.0 * static_cast<double>(a)) << a << " then " << b;
  EXPECT_GT(static_cast<double>(b), 3.0 * static_cast<double>(a)) << a << " then " << b;
}

}  // namespace
}  // namespace bondsim::dae::test
