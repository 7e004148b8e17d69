// simplification rules, checked on the printed result
#include "bondsim/expr/simplify.h"

#include <gtest/gtest.h>

#include <numbers>

#include "bondsim/expr/operators.h"
#include "bondsim/expr/parser.h"
#include "bondsim/expr/printer.h"
#include "bondsim/expr/program.h"
#include "test_support.h"

namespace bondsim::expr {
namespace {

struct SimplifyCase {
  const char* text;
  const char* simplified;
};

/// readable ctest names
void PrintTo(const SimplifyCase& c, std::ostream* os) {
  *os << testing::safeName(c.text);
}

class SimplifyRule : public ::testing::TestWithParam<SimplifyCase> {};

TEST_P(SimplifyRule, GivesTheExpectedText) {
  EXPECT_EQ(toString(simplify(parse(GetParam().text))), GetParam().simplified) << GetParam().text;
}

INSTANTIATE_TEST_SUITE_P(
    Rules, SimplifyRule,
    ::testing::Values(
        SimplifyCase{"x > 1 ? 0 : -0", "0"}, SimplifyCase{"x > 1 ? 2 : 2", "2"},
        SimplifyCase{"x*1", "x"}, SimplifyCase{"1*x", "x"}, SimplifyCase{"x*0", "0"},
        SimplifyCase{"0*sin(x)", "0"}, SimplifyCase{"x + 0", "x"}, SimplifyCase{"0 + x", "x"},
        SimplifyCase{"x - 0", "x"}, SimplifyCase{"0 - x", "-x"}, SimplifyCase{"--x", "x"},
        SimplifyCase{"-(-(-x))", "-x"}, SimplifyCase{"x^1", "x"}, SimplifyCase{"x^0", "1"},
        SimplifyCase{"1^x", "1"}, SimplifyCase{"x/1", "x"}, SimplifyCase{"0/x", "0"},
        SimplifyCase{"x*-1", "-x"}, SimplifyCase{"2*3*x", "6*x"}, SimplifyCase{"2*(3*x)", "6*x"},
        SimplifyCase{"x*2", "2*x"}, SimplifyCase{"(x*2)*3", "6*x"},
        SimplifyCase{"x + 1 + 2", "x + 3"}, SimplifyCase{"1 + x", "x + 1"},
        SimplifyCase{"x - 1 - 2", "x - 3"}, SimplifyCase{"x + 1 - 3", "x - 2"},
        SimplifyCase{"x - 1 + 4", "x + 3"}, SimplifyCase{"x + -2", "x - 2"},
        SimplifyCase{"x - -2", "x + 2"}, SimplifyCase{"a + -b", "a - b"},
        SimplifyCase{"-a + b", "b - a"}, SimplifyCase{"a - -b", "a + b"},
        SimplifyCase{"-(a - b)", "b - a"}, SimplifyCase{"x - x", "0"}, SimplifyCase{"x + x", "2*x"},
        SimplifyCase{"x*x", "x^2"}, SimplifyCase{"x^2*x", "x^3"}, SimplifyCase{"-x*-y", "x*y"},
        SimplifyCase{"-x*y", "-(x*y)"}, SimplifyCase{"3*-y", "-3*y"},
        SimplifyCase{"-x/y", "-(x/y)"}, SimplifyCase{"x/-1", "-x"},
        SimplifyCase{"sin(0) + cos(0)", "1"}, SimplifyCase{"2^10", "1024"},
        SimplifyCase{"mod(-7, 3)", "-1"}, SimplifyCase{"1 < 2", "1"},
        SimplifyCase{"log(-1)", "log(-1)"}, SimplifyCase{"1/0", "1/0"},
        SimplifyCase{"1 ? a : b", "a"}, SimplifyCase{"0 ? a : b", "b"},
        SimplifyCase{"c ? a + 0 : a", "a"}, SimplifyCase{"0 && x", "0"},
        SimplifyCase{"x || 2", "1"}, SimplifyCase{"abs(-x)", "abs(x)"},
        SimplifyCase{"abs(abs(x))", "abs(x)"}, SimplifyCase{"min(x, x)", "x"},
        SimplifyCase{"sin(x*1 + 0)^1", "sin(x)"}, SimplifyCase{"2*x/2", "x"},
        SimplifyCase{"6*x/3", "2*x"}, SimplifyCase{"5*x/6", "5*x/6"},
        SimplifyCase{"3*(2/x)", "6/x"}, SimplifyCase{"y*(1/x)", "y/x"},
        SimplifyCase{"(1/x)*y", "y/x"}));

TEST(Simplify, KeepsPiSymbolic) {
  EXPECT_EQ(toString(simplify(parse("5*pi/6"))), "5*pi/6");
  EXPECT_EQ(toString(simplify(parse("2*(3*pi)"))), "6*pi");
  EXPECT_EQ(toString(simplify(parse("pi*2 + 0"))), "2*pi");
  EXPECT_EQ(toString(simplify(parse("pi*1"))), "pi");
  // the compiler folds it into one constant
  const Program p = compile(parse("5*pi/6"), SlotMap());
  EXPECT_TRUE(p.instructions().empty());
  EXPECT_EQ(p.evaluate(std::vector<double>{}), 5.0 * std::numbers::pi / 6.0);
}

TEST(Simplify, OperatorsBuildSimplifiedTrees) {
  const Expr x = Expr::variable("x");
  EXPECT_EQ(toString(x * 1.0 + 0.0), "x");
  EXPECT_EQ(toString(2.0 * x * 3.0), "6*x");
  EXPECT_EQ(toString(-(-x)), "x");
  EXPECT_EQ(toString(pow(x, 1.0)), "x");
  EXPECT_EQ(toString(0.0 - x), "-x");
  EXPECT_EQ(toString(apply(Op::Sin, {x / 1.0})), "sin(x)");
}

TEST(Simplify, SharedSubtreesStayShared) {
  const Expr inner = parse("sin(x + 0)");
  const Expr e = Expr::make(Op::Add, {inner, Expr::make(Op::Mul, {inner, Expr(2.0)})});
  const Expr s = simplify(e);
  EXPECT_EQ(toString(s), "sin(x) + 2*sin(x)");
  EXPECT_EQ(s.arg(0).id(), s.arg(1).arg(1).id());
}

TEST(Simplify, MakeChecksTheOperandCount) {
  EXPECT_THROW(Expr::make(Op::Add, {Expr(1.0)}), std::invalid_argument);
  EXPECT_THROW(Expr::make(Op::Constant, {}), std::invalid_argument);
  EXPECT_THROW(apply(Op::Cond, {Expr(1.0)}), std::invalid_argument);
  EXPECT_THROW(apply(Op::Variable, {}), std::invalid_argument);
  try {
    Expr::make(Op::Atan2, {Expr(1.0)});
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "Expr::make: 'atan2' takes 2 operands, got 1");
  }
}

}  // namespace
}  // namespace bondsim::expr
