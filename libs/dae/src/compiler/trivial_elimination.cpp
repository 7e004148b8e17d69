#include "trivial_elimination.h"

#include <bondsim/expr/derivative.h>
#include <bondsim/expr/operators.h>
#include <bondsim/expr/simplify.h>
#include <bondsim/expr/slot_map.h>
#include <bondsim/expr/tree_eval.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <unordered_map>

namespace bondsim::dae::compiler {

using expr::Expr;

namespace {

class Eliminator {
 public:
  explicit Eliminator(const FlatSystem& sys) : sys_(sys) {}

  // r as sum c_i v_i + rest with constant c_i and rest free of unknowns; false if not affine
  struct Affine {
    std::map<std::string, double> coefficient;
    Expr rest = Expr::constant(0.0);
  };
  // whether e reads an unknown; memo (per node) makes a walk over all subtrees linear
  using UnknownMemo = std::unordered_map<const void*, bool>;
  bool hasUnknown(const Expr& e, UnknownMemo& memo) const {
    if (e.isConstant()) return false;
    if (e.isVariable()) return sys_.unknownIndex.count(e.name()) != 0;
    if (const auto it = memo.find(e.id()); it != memo.end()) return it->second;
    bool any = false;
    for (const Expr& a : e.args()) any = hasUnknown(a, memo) || any;
    memo.emplace(e.id(), any);
    return any;
  }
  static bool numeric(const Expr& e, double& value) {
    if (!expr::freeVariables(e).empty()) return false;
    value = expr::evaluateTree(e, expr::SlotMap(), {});
    return std::isfinite(value);
  }
  bool affine(const Expr& e, double scale, Affine& out) const {
    UnknownMemo memo;
    return affine(e, scale, out, memo);
  }
  bool affine(const Expr& e, double scale, Affine& out, UnknownMemo& memo) const {
    using expr::Op;
    if (!hasUnknown(e, memo)) {
      out.rest = out.rest + Expr::constant(scale) * e;
      return true;
    }
    double c = 0.0;
    switch (e.op()) {
      case Op::Variable:
        out.coefficient[e.name()] += scale;
        return true;
      case Op::Neg:
        return affine(e.arg(0), -scale, out, memo);
      case Op::Add:
        return affine(e.arg(0), scale, out, memo) && affine(e.arg(1), scale, out, memo);
      case Op::Sub:
        return affine(e.arg(0), scale, out, memo) && affine(e.arg(1), -scale, out, memo);
      case Op::Mul:
        if (numeric(e.arg(0), c)) return affine(e.arg(1), scale * c, out, memo);
        if (numeric(e.arg(1), c)) return affine(e.arg(0), scale * c, out, memo);
        return false;
      case Op::Div:
        if (numeric(e.arg(1), c) && c != 0.0) return affine(e.arg(0), scale / c, out, memo);
        return false;
      default:
        return false;
    }
  }

  // the factors of a product tree (through -, * and the numerator of /)
  static void factors(const Expr& e, std::vector<Expr>& out) {
    using expr::Op;
    if (e.op() == Op::Neg) return factors(e.arg(0), out);
    if (e.op() == Op::Mul) {
      factors(e.arg(0), out);
      factors(e.arg(1), out);
      return;
    }
    if (e.op() == Op::Div) return factors(e.arg(0), out);
    out.push_back(e);
  }

  // c * u = 0 with an algebraic unknown u that c does not mention: u = 0, the regular branch
  // (where c = 0 the equation's row is singular); a TF whose effort side is free gives this
  bool tryZeroProduct(const Expr& r) {
    std::vector<Expr> parts;
    factors(r, parts);
    if (parts.size() < 2) return false;
    int pick = -1;
    for (std::size_t i = 0; i < parts.size(); ++i) {
      if (!parts[i].isVariable()) continue;
      const auto found = sys_.unknownIndex.find(parts[i].name());
      if (found == sys_.unknownIndex.end() || sys_.unknowns[found->second].differential) continue;
      if (pick >= 0) return false;  // two unknown factors: the branch is not determined
      pick = static_cast<int>(i);
    }
    if (pick < 0) return false;
    const std::string& u = parts[static_cast<std::size_t>(pick)].name();
    for (std::size_t i = 0; i < parts.size(); ++i) {
      if (static_cast<int>(i) == pick) continue;
      const auto vars = expr::freeVariables(parts[i]);
      if (std::find(vars.begin(), vars.end(), u) != vars.end()) return false;
    }
    record(u, Expr::constant(0.0));
    return true;
  }

  // tries to solve residual r for one algebraic unknown; true if it did
  bool tryEliminate(const Expr& r) {
    Affine form;
    if (!affine(r, 1.0, form)) return tryZeroProduct(r);
    std::vector<std::string> vars;
    std::vector<double> coefficient;
    for (const auto& [v, c] : form.coefficient) {
      if (c == 0.0) continue;
      vars.push_back(v);
      coefficient.push_back(c);
    }
    // aliases (two unknowns), or one algebraic unknown given by states and time
    std::size_t algebraic = 0;
    for (const auto& v : vars)
      algebraic += sys_.unknowns[sys_.unknownIndex.at(v)].differential ? 0 : 1;
    if (vars.empty() || (vars.size() > 2 && algebraic != 1)) return false;
    const Expr rest = expr::simplify(form.rest);
    // eliminate an algebraic unknown with a usable pivot, the longer name first
    int pick = -1;
    for (std::size_t i = 0; i < vars.size(); ++i) {
      const FlatUnknown& u = sys_.unknowns[sys_.unknownIndex.at(vars[i])];
      if (u.differential || std::abs(coefficient[i]) < 1e-300) continue;
      if (pick < 0 || vars[i].size() > vars[pick].size()) pick = static_cast<int>(i);
    }
    if (pick < 0) return false;
    Expr value = rest;
    for (std::size_t i = 0; i < vars.size(); ++i) {
      if (static_cast<int>(i) != pick)
        value = value + Expr::constant(coefficient[i]) * Expr::variable(vars[i]);
    }
    value = expr::simplify(-value / Expr::constant(coefficient[pick]));
    record(vars[pick], value);
    return true;
  }

  Expr apply(const Expr& e) const {
    return sub_.empty() ? e : expr::simplify(expr::substitute(e, sub_));
  }
  expr::Substitution& substitution() { return sub_; }

 private:
  // keeps every entry of sub_ in terms of kept unknowns only
  void record(const std::string& name, const Expr& value) {
    for (const std::string& user : users_[name]) {
      Expr& e = sub_.at(user);
      e = expr::simplify(expr::substitute(e, name, value));
      for (const auto& v : expr::freeVariables(value)) users_[v].insert(user);
    }
    users_.erase(name);
    sub_.emplace(name, value);
    for (const auto& v : expr::freeVariables(value)) users_[v].insert(name);
  }

  const FlatSystem& sys_;
  expr::Substitution sub_;
  std::map<std::string, std::set<std::string>> users_;
};

}  // namespace

ReducedSystem eliminateTrivialEquations(const FlatSystem& sys, bool enabled) {
  const std::size_t ne = sys.equations.size();
  std::vector<Expr> current(ne);
  std::vector<bool> active(ne, true);
  for (std::size_t i = 0; i < ne; ++i) current[i] = sys.equations[i].residual;
  Eliminator eliminator(sys);
  // sweep until nothing more is trivial
  for (int pass = 0; enabled && pass < 64; ++pass) {
    bool changed = false;
    for (std::size_t i = 0; i < ne; ++i) {
      if (!active[i] || sys.equations[i].differential) continue;
      current[i] = eliminator.apply(current[i]);
      if (eliminator.tryEliminate(current[i])) {
        active[i] = false;
        changed = true;
      }
    }
    if (!changed) break;
  }
  ReducedSystem out;
  out.eliminated = eliminator.substitution();
  for (int differential = 1; differential >= 0; --differential) {
    for (std::size_t i = 0; i < ne; ++i) {
      if (!active[i] || sys.equations[i].differential != (differential == 1)) continue;
      out.equations.push_back(i);
      out.residuals.push_back(eliminator.apply(current[i]));
    }
    for (std::size_t j = 0; j < sys.unknowns.size(); ++j) {
      const FlatUnknown& u = sys.unknowns[j];
      if (u.differential == (differential == 1) && !out.eliminated.count(u.name))
        out.unknowns.push_back(j);
    }
  }
  return out;
}

void carryStartGuesses(FlatSystem& system, const ReducedSystem& reduced) {
  for (const auto& [name, value] : reduced.eliminated) {
    const auto x = system.unknownIndex.find(name);
    if (x == system.unknownIndex.end() || !system.unknowns[x->second].guessed) continue;
    const auto free = expr::freeVariables(value);
    if (free.size() != 1) continue;
    const auto y = system.unknownIndex.find(free.front());
    if (y == system.unknownIndex.end()) continue;
    FlatUnknown& kept = system.unknowns[y->second];
    if (kept.differential || kept.guessed) continue;
    // affine in y: b = x(0), a = x(1) - b
    const auto at = [&](double v) {
      const expr::Expr e =
          expr::simplify(expr::substitute(value, {{free.front(), expr::Expr::constant(v)}}));
      return e.isConstant() ? e.value() : std::nan("");
    };
    const double b = at(0.0);
    const double a = at(1.0) - b;
    if (!std::isfinite(a) || !std::isfinite(b) || a == 0.0) continue;
    kept.initial = (system.unknowns[x->second].initial - b) / a;
    kept.guessed = true;
  }
}

void guessFromElimination(FlatSystem& system, const ReducedSystem& reduced,
                          const std::vector<DiscreteEvent>& events) {
  expr::Substitution known;
  for (const auto& u : system.unknowns) {
    known.emplace(u.name, Expr::constant(u.initial));
    if (u.differential) known.emplace(derivativeName(u.name), Expr::constant(0.0));
  }
  known.emplace("t", Expr::constant(0.0));
  const expr::Substitution direct = directValues(events, [](const Expr& e) { return e; });
  for (const auto& [name, value] : reduced.eliminated) {
    const auto x = system.unknownIndex.find(name);
    if (x == system.unknownIndex.end()) continue;
    FlatUnknown& unknown = system.unknowns[x->second];
    if (unknown.differential || unknown.guessed) continue;
    const Expr e =
        expr::simplify(expr::substitute(expr::simplify(expr::substitute(value, direct)), known));
    if (e.isConstant() && std::isfinite(e.value())) unknown.initial = e.value();
  }
}

}  // namespace bondsim::dae::compiler
