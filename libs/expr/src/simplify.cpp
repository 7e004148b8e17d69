// local rewrite rules, applied bottom-up by the smart constructor simplified()
#include "bondsim/expr/simplify.h"

#include <cmath>
#include <unordered_map>

#include "node.h"
#include "simplify_rules.h"

namespace bondsim::expr {
namespace {

using detail::is;
using detail::isNumber;

Expr num(double v) {
  return Expr::constant(v);
}

// folds op over constant operands when the result is a finite number
bool tryFold(Op op, const std::vector<Expr>& args, Expr& result) {
  double values[3];
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (!isNumber(args[i])) return false;
    values[i] = args[i].value();
  }
  const double r = applyOp(op, std::span<const double>(values, args.size()));
  if (!std::isfinite(r)) return false;
  result = num(r);
  return true;
}

// one known operand decides && (false) and || (true) regardless of the other
Expr simplifyLogic(Op op, const Expr& a, const Expr& b) {
  const bool decided =
      op == Op::And ? (is(a, 0.0) || is(b, 0.0))
                    : ((isNumber(a) && a.value() != 0.0) || (isNumber(b) && b.value() != 0.0));
  if (decided) return num(op == Op::And ? 0.0 : 1.0);
  return Expr::make(op, {a, b});
}

}  // namespace

Expr simplified(Op op, std::vector<Expr> args) {
  // leaves and wrong operand counts: Expr::make throws the matching error
  if (arity(op) == 0 || static_cast<int>(args.size()) != arity(op)) {
    return Expr::make(op, std::move(args));
  }
  if (op == Op::Cond) {
    if (isNumber(args[0])) return args[0].value() != 0.0 ? args[1] : args[2];
    if (args[1] == args[2]) return args[1];
    // equal numbers, 0 and -0 included (derivatives of held branches give c ? 0 : -0)
    if (isNumber(args[1]) && isNumber(args[2]) && args[1].value() == args[2].value()) {
      return num(args[1].value() == 0.0 ? 0.0 : args[1].value());
    }
    return Expr::make(op, std::move(args));
  }
  Expr folded;
  if (tryFold(op, args, folded)) return folded;
  switch (op) {
    case Op::Neg:
      return detail::simplifyNeg(args[0]);
    case Op::Add:
      return detail::simplifyAdd(args[0], args[1]);
    case Op::Sub:
      return detail::simplifySub(args[0], args[1]);
    case Op::Mul:
      return detail::simplifyMul(args[0], args[1]);
    case Op::Div:
      return detail::simplifyDiv(args[0], args[1]);
    case Op::Pow:
      return detail::simplifyPow(args[0], args[1]);
    case Op::And:
    case Op::Or:
      return simplifyLogic(op, args[0], args[1]);
    case Op::Abs:
      if (args[0].op() == Op::Neg || args[0].op() == Op::Abs) {
        return simplified(Op::Abs, {args[0].arg(0)});
      }
      break;
    case Op::Min:
    case Op::Max:
      if (args[0] == args[1]) return args[0];
      break;
    default:
      break;
  }
  return Expr::make(op, std::move(args));
}

namespace {

Expr simplifyMemo(const Expr& e, std::unordered_map<const Node*, Expr>& memo) {
  if (e.args().empty()) return e;
  if (auto it = memo.find(e.id()); it != memo.end()) return it->second;
  std::vector<Expr> args;
  args.reserve(e.args().size());
  for (const Expr& a : e.args()) args.push_back(simplifyMemo(a, memo));
  Expr result = simplified(e.op(), std::move(args));
  memo.emplace(e.id(), result);
  return result;
}

}  // namespace

Expr simplify(const Expr& e) {
  checkDepth(e, "simplify");
  std::unordered_map<const Node*, Expr> memo;
  return simplifyMemo(e, memo);
}

}  // namespace bondsim::expr
