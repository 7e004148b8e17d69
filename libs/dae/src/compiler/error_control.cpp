#include "error_control.h"

#include <bondsim/expr/derivative.h>
#include <bondsim/expr/operators.h>
#include <bondsim/expr/simplify.h>

#include "compile_steps.h"
#include "event_lowering.h"
#include "structural_analysis.h"

#include <map>
#include <optional>

namespace bondsim::dae::compiler {

namespace {

// a root of the argument gives an unbounded slope: sqrt, or a power 0 < p < 1
bool hasUnboundedSlope(const expr::Expr& e) {
  std::set<const void*> seen;
  std::vector<expr::Expr> stack{e};
  while (!stack.empty()) {
    const expr::Expr x = stack.back();
    stack.pop_back();
    if (x.args().empty() || !seen.insert(x.id()).second) continue;
    if (x.op() == expr::Op::Sqrt) return true;
    if (x.op() == expr::Op::Pow && x.arg(1).isConstant() && x.arg(1).value() > 0.0 &&
        x.arg(1).value() < 1.0)
      return true;
    for (const expr::Expr& a : x.args()) stack.push_back(a);
  }
  return false;
}

// the algebraic block: rows states..N-1 on unknowns states..N-1 (a state is given there)
Incidence algebraicBlock(const std::vector<expr::Expr>& residuals, std::size_t states,
                         const std::vector<std::string>& unknowns) {
  const Incidence all = incidence(residuals, {}, unknowns);
  Incidence block;
  block.unknownNames.assign(unknowns.begin() + static_cast<long>(states), unknowns.end());
  for (std::size_t i = states; i < unknowns.size(); ++i) {
    std::vector<std::size_t> row;
    for (std::size_t v : all.rows[i]) {
      if (v >= states) row.push_back(v - states);
    }
    block.rows.push_back(std::move(row));
  }
  return block;
}

// u from a row linear in it with a constant coefficient, c u + h = 0: -h / c; empty otherwise
std::optional<expr::Expr> solvedLinearly(const expr::Expr& row, const std::string& u) {
  const expr::Expr c = expr::simplify(expr::differentiate(row, u));
  if (!c.isConstant() || c.value() == 0.0) return std::nullopt;
  // linear in u: -h / c is the row with u = 0, over -c
  const expr::Expr value = expr::simplify(
      expr::substitute(row, expr::Substitution{{u, expr::Expr::constant(0.0)}}) / (-c.value()));
  if (expr::dependsOn(value, u)) return std::nullopt;
  return value;
}

// each value in the tested unknowns only; one still reading a marked unknown after as many
// rounds as there are values is in a loop and is dropped (its unknown stays tested)
void close(expr::Substitution& values) {
  const auto readsMarked = [&](const expr::Expr& e) {
    for (const auto& v : expr::freeVariables(e)) {
      if (values.count(v)) return true;
    }
    return false;
  };
  for (std::size_t round = 0; round <= values.size(); ++round) {
    bool open = false;
    for (auto& [name, value] : values) {
      if (!readsMarked(value)) continue;
      value = expr::simplify(expr::substitute(value, values));
      open = true;
    }
    if (!open) return;
  }
  for (auto it = values.begin(); it != values.end();) {
    it = readsMarked(it->second) ? values.erase(it) : std::next(it);
  }
}

}  // namespace

UntestedAlgebraics untestedAlgebraics(const std::vector<expr::Expr>& residuals, std::size_t states,
                                      const std::vector<std::string>& unknowns,
                                      const std::set<std::string>& switchedSlots) {
  const std::size_t n = unknowns.size();
  UntestedAlgebraics out;
  out.marked.assign(n, false);
  if (residuals.size() != n || states >= n) return out;
  std::map<std::string, std::size_t> index;
  for (std::size_t i = states; i < n; ++i) index.emplace(unknowns[i], i - states);
  // which row each algebraic unknown is solved from, and which rows read each
  const Incidence block = algebraicBlock(residuals, states, unknowns);
  const std::vector<long> solvedFor = matchEquations(block);
  const std::size_t m = n - states;
  std::vector<std::vector<std::size_t>> readers(m);
  for (std::size_t j = 0; j < m; ++j) {
    for (std::size_t v : block.rows[j]) readers[v].push_back(j);
  }
  std::vector<std::size_t> work;
  // the laws themselves: u - g with a kink or a mode in g; an unbounded slope spreads (a kink or
  // a mode is smooth between the events at its roots, and a state's rate that stays in the test
  // keeps the state's polynomial accurate)
  for (std::size_t j = 0; j < m; ++j) {
    const expr::Expr& r = residuals[states + j];
    if (r.op() != expr::Op::Sub || !r.arg(0).isVariable()) continue;
    const auto u = index.find(r.arg(0).name());
    if (u == index.end() || out.values.count(u->first) || expr::dependsOn(r.arg(1), u->first))
      continue;
    if (!hasKinks(r.arg(1), switchedSlots)) continue;
    out.values.emplace(u->first, r.arg(1));
    if (hasUnboundedSlope(r.arg(1))) work.push_back(u->second);
  }
  // the aliases: what is solved from a row that reads a spreading one
  while (!work.empty()) {
    const std::size_t u = work.back();
    work.pop_back();
    for (std::size_t row : readers[u]) {
      if (solvedFor[row] < 0) continue;
      const std::string& v = unknowns[states + static_cast<std::size_t>(solvedFor[row])];
      if (out.values.count(v)) continue;
      if (auto value = solvedLinearly(residuals[states + row], v)) {
        out.values.emplace(v, *value);
        work.push_back(static_cast<std::size_t>(solvedFor[row]));
      }
    }
  }
  close(out.values);
  for (std::size_t i = states; i < n; ++i) out.marked[i] = out.values.count(unknowns[i]) > 0;
  return out;
}

}  // namespace bondsim::dae::compiler
