#include "event_lowering.h"

#include <bondsim/expr/operators.h>
#include <bondsim/expr/simplify.h>
#include <bondsim/expr/substitute.h>

#include <unordered_set>

namespace bondsim::dae::compiler {

using expr::Expr;
using expr::Op;

namespace {

bool isConstantTree(const Expr& e) {
  return expr::freeVariables(e).empty();
}

}  // namespace

std::string EventLowering::newSlot() {
  slots_.push_back("event:" + std::to_string(slots_.size()));
  return slots_.back();
}

Expr EventLowering::makeEvent(EventKind kind, const Expr& a, const Expr& b) {
  DiscreteEvent ev{kind, a, b, newSlot(), "", "", roots_.size(), 1};
  const Expr v = Expr::variable(ev.value);
  switch (kind) {
    case EventKind::Mod:
      ev.low = newSlot();
      ev.high = newSlot();
      roots_.push_back(a - b * Expr::variable(ev.low));
      roots_.push_back(a - b * Expr::variable(ev.high));
      ev.roots = 2;
      break;
    case EventKind::Floor:
      roots_.push_back(a - v);
      roots_.push_back(a - (v + 1.0));
      ev.roots = 2;
      break;
    case EventKind::Sign:
      roots_.push_back(a);
      break;
    case EventKind::Less:
    case EventKind::Greater:
      roots_.push_back(a - b);
      break;
  }
  events_.push_back(ev);
  return v;
}

Expr EventLowering::lower(const Expr& e) {
  if (e.args().empty()) return e;
  auto hit = memo_.find(e.id());
  if (hit != memo_.end()) return hit->second.second;
  std::vector<Expr> args;
  for (const Expr& a : e.args()) args.push_back(lower(a));
  const Op op = e.op();
  const bool discontinuous = op == Op::Mod || op == Op::Floor || op == Op::Sign || op == Op::Abs ||
                             op == Op::Lt || op == Op::Le || op == Op::Gt || op == Op::Ge ||
                             op == Op::Min || op == Op::Max;
  Expr result = Expr::make(op, args);
  if (discontinuous && !isConstantTree(result)) {
    // one event per distinct operation
    Expr replacement;
    bool found = false;
    for (const auto& [original, repl] : made_) {
      if (original == result) {
        replacement = repl;
        found = true;
        break;
      }
    }
    if (!found) {
      const Expr& a = args[0];
      const Expr b = args.size() > 1 ? args[1] : Expr::constant(0.0);
      switch (op) {
        case Op::Mod:
          replacement = a - b * makeEvent(EventKind::Mod, a, b);
          break;
        case Op::Floor:
          replacement = makeEvent(EventKind::Floor, a, b);
          break;
        case Op::Sign:
          replacement = makeEvent(EventKind::Sign, a, b);
          break;
        case Op::Abs:
          replacement = makeEvent(EventKind::Sign, a, b) * a;
          break;
        case Op::Lt:
        case Op::Le:
          replacement = makeEvent(EventKind::Less, a, b);
          break;
        case Op::Gt:
        case Op::Ge:
          replacement = makeEvent(EventKind::Greater, a, b);
          break;
        case Op::Min:
          replacement = expr::apply(Op::Cond, {makeEvent(EventKind::Less, a, b), a, b});
          break;
        default:  // Max
          replacement = expr::apply(Op::Cond, {makeEvent(EventKind::Greater, a, b), a, b});
          break;
      }
      made_.emplace_back(result, replacement);
    }
    result = replacement;
  } else {
    result = expr::apply(op, args);
  }
  memo_.emplace(e.id(), std::make_pair(e, result));
  return result;
}

std::vector<bool> eventsUsedBy(const std::vector<DiscreteEvent>& events,
                               const std::vector<Expr>& residuals,
                               const std::function<Expr(const Expr&)>& reduce) {
  std::unordered_set<std::string> names;
  for (const Expr& r : residuals) {
    for (auto& v : expr::freeVariables(r)) names.insert(std::move(v));
  }
  std::vector<bool> used(events.size(), false);
  // an event's arguments only use earlier events: one backward pass closes the set
  for (std::size_t k = events.size(); k-- > 0;) {
    const DiscreteEvent& ev = events[k];
    if (!names.count(ev.value) && !names.count(ev.low) && !names.count(ev.high)) continue;
    used[k] = true;
    for (const Expr& arg : {reduce(ev.a), reduce(ev.b)}) {
      for (auto& v : expr::freeVariables(arg)) names.insert(std::move(v));
    }
  }
  return used;
}

expr::Substitution directValues(const std::vector<DiscreteEvent>& events,
                                const std::function<Expr(const Expr&)>& reduce) {
  expr::Substitution direct;
  // events are made inner first, so earlier entries resolve the later ones' arguments
  for (const DiscreteEvent& ev : events) {
    const Expr a = expr::simplify(expr::substitute(reduce(ev.a), direct));
    const Expr b = expr::simplify(expr::substitute(reduce(ev.b), direct));
    Expr value;
    switch (ev.kind) {
      case EventKind::Mod: {
        const Expr q = a / b;
        value = expr::apply(Op::Cond, {expr::apply(Op::Ge, {q, Expr::constant(0.0)}),
                                       expr::apply(Op::Floor, {q}), -expr::apply(Op::Floor, {-q})});
        break;
      }
      case EventKind::Floor:
        value = expr::apply(Op::Floor, {a});
        break;
      case EventKind::Sign:
        value = expr::apply(Op::Sign, {a});
        break;
      case EventKind::Less:
        value = expr::apply(Op::Lt, {a, b});
        break;
      case EventKind::Greater:
        value = expr::apply(Op::Gt, {a, b});
        break;
    }
    direct.emplace(ev.value, value);
  }
  return direct;
}

}  // namespace bondsim::dae::compiler
