// the compiler's passes grow linearly with the model: counted in expression nodes walked
// (expr::walkedNodes) and matching entries read (compiler::matchingVisits), never in wall time
#include <gtest/gtest.h>

#include <bondsim/expr/operators.h>
#include <bondsim/expr/substitute.h>

#include <algorithm>
#include <string>
#include <vector>

#include "bondsim/dae/compiled_model.h"
#include "compiler/bipartite_matching.h"
#include "compiler/flat_system.h"
#include "compiler/output_partition.h"
#include "compiler/pass_log.h"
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
  model.outputs = {{"x0", "K0.q", 0, ""}};
  return model;
}

// the work of the whole compile (nodes walked + matching entries read), and of each pass
long long workCompiling(int cells, std::size_t& states, std::vector<PassTiming>& passes) {
  const bondgraph::Model model = chain(cells);
  const long long before = compiler::compilerWork();
  const CompiledModel compiled = compileModel(model);
  states = compiled.size();
  passes = compiled.info().passes;
  return compiler::compilerWork() - before;
}

TEST(CompilerScaling, CompilingAFourTimesLongerChainDoesAboutFourTimesTheWork) {
  std::size_t small = 0, large = 0;
  std::vector<PassTiming> smallPasses, largePasses;
  const long long a = workCompiling(250, small, smallPasses);
  const long long b = workCompiling(1000, large, largePasses);
  EXPECT_EQ(small, 500u);
  EXPECT_EQ(large, 2000u);
  // linear passes: 4x (a quadratic one would make it 16x)
  EXPECT_LT(static_cast<double>(b), 5.0 * static_cast<double>(a)) << a << " then " << b;
  EXPECT_GT(static_cast<double>(b), 3.0 * static_cast<double>(a)) << a << " then " << b;
  // and pass by pass, each named in the report
  ASSERT_EQ(smallPasses.size(), largePasses.size());
  long long passWork = 0;
  for (std::size_t i = 0; i < smallPasses.size(); ++i) {
    const PassTiming& s = smallPasses[i];
    const PassTiming& l = largePasses[i];
    EXPECT_EQ(s.name, l.name);
    EXPECT_FALSE(s.name.empty());
    EXPECT_LE(static_cast<double>(l.work), 5.0 * static_cast<double>(s.work) + 16.0)
        << s.name << ": " << s.work << " then " << l.work;
    passWork += l.work;
  }
  EXPECT_EQ(passWork, b);
}

// equation i mentions v_i and v_{i+1}; listed so that the greedy start takes v_{i+1} for every
// equation but the last, which is left with nothing: the perfect matching needs an augmenting
// path along the whole chain
std::vector<std::vector<std::size_t>> staircases(std::size_t chains, std::size_t length) {
  std::vector<std::vector<std::size_t>> rows;
  for (std::size_t c = 0; c < chains; ++c) {
    const std::size_t base = c * length;
    for (std::size_t i = 0; i + 1 < length; ++i) rows.push_back({base + i + 1, base + i});
    rows.push_back({base + length - 1});
  }
  return rows;
}

long long visitsMatching(std::size_t chains, std::size_t length, std::size_t& matched) {
  const auto rows = staircases(chains, length);
  const long long before = compiler::matchingVisits();
  const std::vector<long> eqToVar = compiler::maximumMatching(rows, chains * length);
  const long long visits = compiler::matchingVisits() - before;
  std::vector<bool> taken(chains * length, false);
  matched = 0;
  for (std::size_t e = 0; e < rows.size(); ++e) {
    if (eqToVar[e] < 0) continue;
    const auto v = static_cast<std::size_t>(eqToVar[e]);
    EXPECT_FALSE(taken[v]) << "unknown " << v << " matched twice";
    EXPECT_NE(std::find(rows[e].begin(), rows[e].end(), v), rows[e].end());
    taken[v] = true;
    ++matched;
  }
  return visits;
}

TEST(CompilerScaling, MatchingLongChainsReadsEachEntryAFewTimes) {
  std::size_t small = 0, large = 0;
  const long long a = visitsMatching(4, 5000, small);
  const long long b = visitsMatching(4, 20000, large);
  EXPECT_EQ(small, 4u * 5000u);  // perfect: v_i for equation i
  EXPECT_EQ(large, 4u * 20000u);
  const long long entries = 4 * (2 * 20000 - 1);
  EXPECT_LT(b, 8 * entries) << "read " << b << " entries of " << entries;
  EXPECT_LT(static_cast<double>(b), 5.0 * static_cast<double>(a)) << a << " then " << b;
}

}  // namespace
}  // namespace bondsim::dae::test
