// Pantelides and dummy derivatives on hand-written residuals: an index-1 system is left alone,
// an index-2 one gains its differentiated constraint, and the two errors name the rows
#include <gtest/gtest.h>

#include <bondsim/bondgraph/model_error.h>
#include <bondsim/expr/parser.h>
#include <bondsim/expr/printer.h>
#include <bondsim/expr/substitute.h>

#include <string>
#include <vector>

#include "compiler/index_reduction.h"

namespace bondsim::dae::compiler {
namespace {

// unknowns (states first) with start values, and rows "component: what" = residual
struct Hand {
  FlatSystem sys;
  ReducedSystem reduced;
  std::vector<expr::Expr> rows;
  std::vector<std::string> names;
  std::size_t states = 0;

  void unknown(const std::string& name, bool state, double start = 0.0) {
    sys.addUnknown(name, name.substr(0, name.find('.')));
    if (state) {
      sys.makeState(name, start);
      ++states;
    } else {
      sys.unknowns.back().initial = start;
    }
    reduced.unknowns.push_back(sys.unknowns.size() - 1);
    names.push_back(name);
  }
  // D_name stands for name' (the parser has no primes)
  void row(const std::string& component, const std::string& text) {
    expr::Substitution primes;
    for (const auto& n : names) primes.emplace("D_" + n, expr::Expr::variable(derivativeName(n)));
    const expr::Expr r = expr::substitute(expr::parse(text), primes);
    sys.addEquation(r, component, "row " + std::to_string(rows.size()));
    reduced.equations.push_back(sys.equations.size() - 1);
    reduced.residuals.push_back(r);
    rows.push_back(r);
  }
  IndexReduction reduce() {
    return reduceIndex(sys, reduced, rows, names, states, [](const expr::Expr& e) { return e; });
  }
};

std::string errorOf(Hand& h) {
  try {
    h.reduce();
  } catch (const bondgraph::ModelError& e) {
    return e.what();
  }
  return "no error";
}

TEST(IndexReduction, AnIndexOneSystemIsLeftAlone) {
  Hand h;
  h.unknown("A.x", true, 1.0);
  h.unknown("A.y", false);
  h.row("A", "D_A.x - A.y");
  h.row("A", "A.y + 2*A.x");
  const IndexReduction r = h.reduce();
  EXPECT_EQ(r.index, 1u);
  EXPECT_TRUE(r.differentiated.empty());
  EXPECT_EQ(h.rows.size(), 2u);
  EXPECT_EQ(h.states, 1u);
}

TEST(IndexReduction, AConstraintOnTwoStatesIsDifferentiatedAndOneLeavesTheStates) {
  // x1' = y, x2' = 2 y with x1 = x2: x2 follows x1 (or the other way round)
  Hand h;
  h.unknown("A.x1", true);
  h.unknown("B.x2", true);
  h.unknown("C.y", false);
  h.row("A", "D_A.x1 - C.y");
  h.row("B", "D_B.x2 - 2*C.y");
  h.row("C", "A.x1 - B.x2 - sin(t)");
  const IndexReduction r = h.reduce();
  EXPECT_EQ(r.index, 2u);
  ASSERT_EQ(r.differentiated, (std::vector<std::string>{"C: row 2"}));
  ASSERT_EQ(r.dummyStates.size(), 1u);
  EXPECT_EQ(h.states, 1u);
  EXPECT_EQ(h.rows.size(), 4u);
  EXPECT_EQ(h.names.size(), 4u);
  EXPECT_EQ(h.names.back(), dummyDerivativeName(r.dummyStates[0]));
  // the differentiated row: x1' - x2' - cos(t), with the dummy in place of its state's x'
  const std::string last = expr::toString(h.rows.back());
  EXPECT_NE(last.find("cos(t)"), std::string::npos) << last;
  EXPECT_NE(last.find("der("), std::string::npos) << last;
  EXPECT_EQ(h.sys.equations.back().what, "d/dt of row 2");
}

TEST(IndexReduction, IndexThreeIsRefusedNamingTheRows) {
  // x1' = x2, x2' = u, x1 = sin(t): u is fixed by the second derivative of the constraint
  Hand h;
  h.unknown("P.x1", true);
  h.unknown("P.x2", true);
  h.unknown("F.u", false);
  h.row("P", "D_P.x1 - P.x2");
  h.row("P", "D_P.x2 - F.u");
  h.row("F", "P.x1 - sin(t)");
  const std::string error = errorOf(h);
  EXPECT_NE(error.find("the structural index is above 2"), std::string::npos) << error;
  EXPECT_NE(error.find("F: row 2"), std::string::npos) << error;
  EXPECT_NE(error.find("only index 2 is reduced"), std::string::npos) << error;
}

TEST(IndexReduction, AConstraintWithoutARegularChoiceAtTheStartIsRefused) {
  // x1 x2 = 0 at x1 = x2 = 0: its derivative x2 x1' + x1 x2' has no non-zero coefficient there
  Hand h;
  h.unknown("A.x1", true);
  h.unknown("B.x2", true);
  h.unknown("C.y", false);
  h.row("A", "D_A.x1 - C.y");
  h.row("B", "D_B.x2 + C.y");
  h.row("C", "A.x1*B.x2");
  const std::string error = errorOf(h);
  EXPECT_NE(error.find("index reduction found no regular choice of states for the "
                       "differentiated constraints C: row 2 at the start values"),
            std::string::npos)
      << error;
}

}  // namespace
}  // namespace bondsim::dae::compiler
