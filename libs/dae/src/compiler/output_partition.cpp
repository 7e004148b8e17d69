#include "output_partition.h"

#include <bondsim/expr/derivative.h>
#include <bondsim/expr/operators.h>
#include <bondsim/expr/simplify.h>

#include <deque>
#include <map>

#include "flat_system.h"

namespace bondsim::dae::compiler {

using expr::Expr;
using expr::Op;

namespace {

// per residual, the unknowns it mentions (x' counts for x)
std::vector<std::vector<std::size_t>> mentions(const std::vector<std::string>& names,
                                               const std::vector<Expr>& residuals) {
  std::map<std::string, std::size_t> index;
  for (std::size_t j = 0; j < names.size(); ++j) {
    index.emplace(names[j], j);
    index.emplace(derivativeName(names[j]), j);
  }
  std::vector<std::vector<std::size_t>> rows;
  for (const Expr& r : residuals) {
    std::vector<std::size_t> row;
    for (const auto& v : expr::freeVariables(r)) {
      auto it = index.find(v);
      if (it != index.end() && (row.empty() || row.back() != it->second)) row.push_back(it->second);
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

// u from r(u) = c u + r(0) = 0 when c is free of u and not zero; false otherwise
bool solveLinear(const Expr& r, const std::string& u, Expr& value) {
  Expr c;
  try {
    c = expr::simplify(expr::differentiate(r, u));
  } catch (const std::exception&) {
    return false;
  }
  if (c.isConstant(0.0) || expr::dependsOn(c, u)) return false;
  value = expr::simplify(-expr::substitute(r, u, Expr::constant(0.0)) / c);
  return true;
}

}  // namespace

OutputPartition partitionOutputs(const std::vector<std::string>& names, std::size_t states,
                                 const std::vector<Expr>& residuals,
                                 const std::vector<Expr>& lowered, bool enabled) {
  const std::size_t n = names.size();
  OutputPartition out;
  out.keptEquation.assign(residuals.size(), true);
  out.outputState.assign(states, false);
  out.stateOfRate.assign(states, 0);
  if (!enabled || residuals.size() != n || lowered.size() != n) return out;
  // each rate equation names the derivative of exactly one state: pair them (one walk each)
  std::map<std::string, std::size_t, std::less<>> stateOfDerivative;
  for (std::size_t x = 0; x < states; ++x) stateOfDerivative.emplace(derivativeName(names[x]), x);
  std::vector<std::size_t> rateOf(states, n);
  for (std::size_t e = 0; e < states; ++e) {
    std::size_t found = n;
    for (const auto& v : expr::freeVariables(residuals[e])) {
      const auto it = stateOfDerivative.find(v);
      if (it == stateOfDerivative.end()) continue;
      if (found != n) return out;
      found = it->second;
    }
    if (found == n || rateOf[found] != n) return out;
    rateOf[found] = e;
  }
  const auto rows = mentions(names, residuals);
  std::vector<std::vector<std::size_t>> users(n);
  for (std::size_t e = 0; e < rows.size(); ++e) {
    for (std::size_t u : rows[e]) users[u].push_back(e);
  }
  std::vector<std::size_t> uses(n);
  for (std::size_t u = 0; u < n; ++u) uses[u] = users[u].size();
  std::vector<bool> active(residuals.size(), true), peeled(n, false);
  // unknowns left with one user, in the order they got there: each is tried once, because
  // its one user stays the same until that user is removed
  std::deque<std::size_t> sinks;
  for (std::size_t u = 0; u < n; ++u) {
    if (uses[u] == 1) sinks.push_back(u);
  }
  const auto remove = [&](std::size_t e) {
    active[e] = false;
    for (std::size_t u : rows[e]) {
      if (--uses[u] == 1) sinks.push_back(u);
    }
  };
  // peel sinks until none is left; peeled algebraic values in peel order
  std::vector<std::pair<std::string, Expr>> order, orderLowered;
  while (!sinks.empty()) {
    const std::size_t u = sinks.front();
    sinks.pop_front();
    if (peeled[u] || uses[u] != 1) continue;
    std::size_t e = 0;
    for (std::size_t candidate : users[u]) {
      if (active[candidate]) e = candidate;
    }
    if (u < states) {
      // a state only its own rate mentions: it stays in IDA, nothing solved with it needs it
      if (e != rateOf[u]) continue;
      peeled[u] = true;
      out.outputState[e] = true;
      out.stateOfRate[e] = u;
      remove(e);
      continue;
    }
    Expr value, valueLowered;
    if (e < states || !solveLinear(residuals[e], names[u], value) ||
        !solveLinear(lowered[e], names[u], valueLowered))
      continue;
    peeled[u] = true;
    out.keptEquation[e] = false;
    remove(e);
    order.emplace_back(names[u], value);
    orderLowered.emplace_back(names[u], valueLowered);
  }
  // later peeled values are upstream of earlier ones: substitute from the last back
  for (std::size_t k = order.size(); k-- > 0;) {
    out.explicitValues.emplace(
        order[k].first, expr::simplify(expr::substitute(order[k].second, out.explicitValues)));
    out.explicitLowered.emplace(
        orderLowered[k].first,
        expr::simplify(expr::substitute(orderLowered[k].second, out.explicitLowered)));
  }
  out.explicitCount = order.size();
  return out;
}

}  // namespace bondsim::dae::compiler
