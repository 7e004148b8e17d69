#include "parameter_scope.h"

#include <bondsim/expr/parser.h>
#include <bondsim/expr/simplify.h>
#include <bondsim/expr/slot_map.h>
#include <bondsim/expr/substitute.h>
#include <bondsim/expr/tree_eval.h>

#include <cmath>

namespace bondsim::dae::compiler {

namespace {

// parse with the property and column in the message
expr::Expr parseProperty(const std::string& text, const std::string& what, const Origin& origin) {
  try {
    return expr::parse(text);
  } catch (const expr::ParseError& e) {
    fail(origin, what + ": column " + std::to_string(e.column()) + ": " + e.reason());
  }
}

}  // namespace

ParameterScope::ParameterScope(const ParameterScope* parent, std::string path, Origin origin)
    : parent_(parent), path_(std::move(path)), origin_(std::move(origin)) {}

void ParameterScope::define(const bondgraph::Parameter& parameter,
                            const ParameterScope* evaluatedIn, const Origin& origin) {
  Entry entry;
  entry.text = parameter.value;
  entry.units = parameter.units;
  entry.evaluatedIn = evaluatedIn == nullptr ? this : evaluatedIn;
  entry.origin = origin;
  if (parameter.line != 0) entry.origin.line = parameter.line;
  auto [it, added] = entries_.insert_or_assign(parameter.name, std::move(entry));
  (void)it;
  if (added) order_.push_back(parameter.name);
}

bool ParameterScope::declares(const std::string& name) const {
  return entries_.count(name) != 0;
}

void ParameterScope::fix(const std::string& name, double value) {
  entries_.at(name).value = value;
}

void ParameterScope::makeLive(const std::string& name, const std::string& slot) {
  entries_.at(name).liveSlot = slot;
}

std::optional<expr::Expr> ParameterScope::lookupExpression(const std::string& name) const {
  auto it = entries_.find(name);
  if (it != entries_.end()) return expression(name, it->second);
  if (parent_ != nullptr) return parent_->lookupExpression(name);
  return std::nullopt;
}

expr::Expr ParameterScope::expression(const std::string& name, Entry& entry) const {
  if (entry.expression) return *entry.expression;
  if (!entry.liveSlot.empty()) {
    evaluate(name, entry);  // its start value, and its own errors first
    entry.expression = expr::Expr::variable(entry.liveSlot);
    return *entry.expression;
  }
  const double value = evaluate(name, entry);
  // a parameter computed from a live one follows it
  const expr::Expr parsed = expr::parse(entry.text);
  bool live = false;
  const ParameterScope& scope = *entry.evaluatedIn;
  const expr::Expr over = expr::substituteWith(parsed, [&](const std::string& v) {
    std::optional<expr::Expr> e = scope.lookupExpression(v);
    live = live || !expr::freeVariables(*e).empty();
    return e;
  });
  entry.expression = live ? expr::simplify(over) : expr::Expr::constant(value);
  return *entry.expression;
}

std::optional<double> ParameterScope::lookup(const std::string& name) const {
  auto it = entries_.find(name);
  if (it != entries_.end()) return evaluate(name, it->second);
  if (parent_ != nullptr) return parent_->lookup(name);
  return std::nullopt;
}

double ParameterScope::evaluate(const std::string& name, Entry& entry) const {
  if (entry.value) return *entry.value;
  const std::string what = "parameter '" + name + "'";
  if (entry.evaluating) fail(entry.origin, what + " depends on itself");
  entry.evaluating = true;
  const expr::Expr parsed = parseProperty(entry.text, what, entry.origin);
  const ParameterScope& scope = *entry.evaluatedIn;
  // the own scope of a default must not find the parameter itself again through the parent
  const expr::Expr folded = expr::substituteWith(parsed, [&](const std::string& v) {
    std::optional<double> value = scope.lookup(v);
    if (!value) fail(entry.origin, what + ": unknown name '" + v + "'");
    return std::optional<expr::Expr>(expr::Expr::constant(*value));
  });
  const double value = expr::evaluateTree(expr::simplify(folded), expr::SlotMap(), {});
  entry.evaluating = false;
  entry.value = value;
  return value;
}

void ParameterScope::collect(std::vector<ParameterValue>& out) const {
  for (const std::string& name : order_) {
    Entry& entry = entries_.at(name);
    out.push_back({path_.empty() ? name : path_ + "." + name, evaluate(name, entry), entry.units});
  }
}

expr::Expr resolveExpression(const std::string& text, const std::string& property,
                             const std::map<std::string, expr::Expr>& local,
                             const ParameterScope& scope, const Origin& origin) {
  const std::string what = "property '" + property + "'";
  const expr::Expr parsed = parseProperty(text, what, origin);
  const expr::Expr resolved = expr::substituteWith(parsed, [&](const std::string& v) {
    auto it = local.find(v);
    if (it != local.end()) return std::optional<expr::Expr>(it->second);
    if (v == "t") return std::optional<expr::Expr>(expr::Expr::variable("t"));
    std::optional<expr::Expr> value = scope.lookupExpression(v);
    if (!value) fail(origin, what + ": unknown name '" + v + "'");
    return value;
  });
  return expr::simplify(resolved);
}

}  // namespace bondsim::dae::compiler
