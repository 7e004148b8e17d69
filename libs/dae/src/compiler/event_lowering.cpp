#include "event_lowering.h"

#include <bondsim/expr/operators.h>
#include <bondsim/expr/printer.h>
#include <bondsim/expr/simplify.h>
#include <bondsim/expr/substitute.h>

#include <algorithm>
#include <set>
#include <unordered_set>

namespace bondsim::dae::compiler {

using expr::Expr;
using expr::Op;

namespace {

bool isConstantTree(const Expr& e) {
  return expr::freeVariables(e).empty();
}

}  // namespace

bool isSwitchKind(EventKind kind) {
  return kind != EventKind::Mod && kind != EventKind::Floor && kind != EventKind::Kink;
}

bool hasKinks(const Expr& e, const std::set<std::string>& switchedSlots) {
  std::unordered_set<const void*> seen;
  std::vector<Expr> stack{e};
  while (!stack.empty()) {
    const Expr x = stack.back();
    stack.pop_back();
    if (x.isVariable() && switchedSlots.count(x.name())) return true;
    if (x.args().empty() || !seen.insert(x.id()).second) continue;
    if (x.op() == Op::Abs) return true;
    for (const Expr& a : x.args()) stack.push_back(a);
  }
  return false;
}

std::vector<Expr> absArguments(const std::vector<Expr>& residuals) {
  std::vector<Expr> found;
  std::unordered_set<const void*> seen;
  std::vector<Expr> stack(residuals.begin(), residuals.end());
  while (!stack.empty()) {
    const Expr e = stack.back();
    stack.pop_back();
    if (e.args().empty() || !seen.insert(e.id()).second) continue;
    if (e.op() == Op::Abs && !isConstantTree(e.arg(0)) &&
        std::find(found.begin(), found.end(), e.arg(0)) == found.end()) {
      found.push_back(e.arg(0));
    }
    for (const Expr& a : e.args()) stack.push_back(a);
  }
  return found;
}

std::string EventLowering::newSlot() {
  slots_.push_back("event:" + std::to_string(slots_.size()));
  return slots_.back();
}

Expr EventLowering::makeEvent(EventKind kind, const Expr& a, const Expr& b, const Expr& original,
                              const std::string& component) {
  DiscreteEvent ev{kind,          a, b, newSlot(), "", "", "", expr::toString(original), component,
                   roots_.size(), 2};
  const Expr v = Expr::variable(ev.value);
  switch (kind) {
    case EventKind::Mod:
      ev.low = newSlot();
      ev.high = newSlot();
      roots_.push_back(a - b * Expr::variable(ev.low));
      roots_.push_back(a - b * Expr::variable(ev.high));
      break;
    case EventKind::Floor:
      roots_.push_back(a - v);
      roots_.push_back(a - (v + 1.0));
      break;
    default: {
      // g - h and g + h: both g while h = 0; a band around g = 0 while g sticks there
      ev.band = newSlot();
      const Expr g = kind == EventKind::Sign ? a : a - b;
      roots_.push_back(g - Expr::variable(ev.band));
      roots_.push_back(g + Expr::variable(ev.band));
      break;
    }
  }
  events_.push_back(ev);
  return v;
}

Expr EventLowering::lower(const Expr& e, const std::string& component) {
  component_ = component;
  if (e.args().empty()) return e;
  auto hit = memo_.find(e.id());
  if (hit != memo_.end()) return hit->second.second;
  std::vector<Expr> args;
  for (const Expr& a : e.args()) args.push_back(lower(a, component));
  const Op op = e.op();
  const bool discontinuous = op == Op::Mod || op == Op::Floor || op == Op::Sign || op == Op::Lt ||
                             op == Op::Le || op == Op::Gt || op == Op::Ge || op == Op::Min ||
                             op == Op::Max;
  Expr result = Expr::make(op, args);
  if (discontinuous && !isConstantTree(result)) {
    // one event per distinct operation
    Expr replacement;
    bool found = false;
    for (auto [it, end] = made_.equal_range(result.hash()); it != end; ++it) {
      if (it->second.first == result) {
        replacement = it->second.second;
        found = true;
        break;
      }
    }
    if (!found) {
      const Expr& a = args[0];
      const Expr b = args.size() > 1 ? args[1] : Expr::constant(0.0);
      const auto event = [&](EventKind kind) { return makeEvent(kind, a, b, result, component_); };
      switch (op) {
        case Op::Mod:
          replacement = a - b * event(EventKind::Mod);
          break;
        case Op::Floor:
          replacement = event(EventKind::Floor);
          break;
        case Op::Sign:
          replacement = event(EventKind::Sign);
          break;
        case Op::Lt:
          replacement = event(EventKind::Less);
          break;
        case Op::Le:
          replacement = event(EventKind::LessEqual);
          break;
        case Op::Gt:
          replacement = event(EventKind::Greater);
          break;
        case Op::Ge:
          replacement = event(EventKind::GreaterEqual);
          break;
        case Op::Min:
          replacement = expr::apply(Op::Cond, {event(EventKind::Less), a, b});
          break;
        default:  // Max
          replacement = expr::apply(Op::Cond, {event(EventKind::Greater), a, b});
          break;
      }
      made_.emplace(result.hash(), std::make_pair(result, replacement));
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
    if (!names.count(ev.value) && !names.count(ev.low) && !names.count(ev.high) &&
        !names.count(ev.band))
      continue;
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
      case EventKind::LessEqual:
        value = expr::apply(Op::Le, {a, b});
        break;
      case EventKind::Greater:
        value = expr::apply(Op::Gt, {a, b});
        break;
      case EventKind::GreaterEqual:
        value = expr::apply(Op::Ge, {a, b});
        break;
      case EventKind::Kink:
        value = Expr::constant(0.0);
        break;
    }
    direct.emplace(ev.value, value);
  }
  return direct;
}

}  // namespace bondsim::dae::compiler
