#include "bond_causality.h"

#include <bondsim/expr/substitute.h>

#include <algorithm>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "bipartite_matching.h"

namespace bondsim::dae::compiler {

using bondgraph::ElementKind;

CausalStructure captureCausalStructure(const FlatSystem& sys) {
  CausalStructure out;
  std::unordered_map<std::string, std::size_t> code;
  for (std::size_t j = 0; j < sys.unknowns.size(); ++j) {
    const FlatUnknown& u = sys.unknowns[j];
    code.emplace(u.name, 2 * j);
    if (u.differential) code.emplace(derivativeName(u.name), 2 * j + 1);
    out.differential.push_back(u.differential);
    out.names.push_back(u.name);
  }
  for (const FlatEquation& eq : sys.equations) {
    std::vector<std::size_t> row;
    for (const auto& v : expr::freeVariables(eq.residual)) {
      if (const auto it = code.find(v); it != code.end()) row.push_back(it->second);
    }
    out.rows.push_back(std::move(row));
    out.components.push_back(eq.component);
  }
  for (const FlatBond& bond : sys.bonds) {
    const auto u = sys.unknownIndex.find(bond.effort);
    out.bondEffort.push_back(u == sys.unknownIndex.end() ? -1 : static_cast<long>(u->second));
  }
  return out;
}

namespace {

// the rows of the causal matching: a state is known and its derivative solved for; in
// derivative causality the reverse
std::vector<std::vector<std::size_t>> causalRows(const CausalStructure& s,
                                                 const std::vector<std::string>& derivativeStates) {
  const std::unordered_set<std::string> dependent(derivativeStates.begin(), derivativeStates.end());
  std::vector<std::vector<std::size_t>> rows;
  for (const auto& encoded : s.rows) {
    std::vector<std::size_t> row;
    for (std::size_t c : encoded) {
      const std::size_t j = c / 2;
      const bool derivative = c % 2 == 1;
      const bool unknown =
          !s.differential[j] || (dependent.count(s.names[j]) ? !derivative : derivative);
      if (unknown) row.push_back(j);
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

// per unknown, the component whose equation computes it in the causal matching ("" where none)
std::vector<std::string> computedBy(const CausalStructure& s,
                                    const std::vector<std::string>& derivativeStates) {
  const std::vector<long> matched =
      maximumMatching(causalRows(s, derivativeStates), s.names.size());
  std::vector<std::string> by(s.names.size());
  for (std::size_t e = 0; e < matched.size(); ++e) {
    if (matched[e] >= 0) by[static_cast<std::size_t>(matched[e])] = s.components[e];
  }
  return by;
}

}  // namespace

std::vector<PortCausality> assignCausality(const CausalStructure& structure,
                                           const std::vector<FlatBond>& bonds,
                                           const std::vector<std::string>& derivativeStates,
                                           const std::vector<std::string>& derivativeComponents) {
  const std::set<std::string> derivative(derivativeComponents.begin(), derivativeComponents.end());
  const std::vector<std::string> by = computedBy(structure, derivativeStates);
  std::vector<PortCausality> out;
  for (std::size_t b = 0; b < bonds.size(); ++b) {
    const FlatBond& bond = bonds[b];
    const long e = b < structure.bondEffort.size() ? structure.bondEffort[b] : -1;
    const bool fromImposes = e >= 0 && by[static_cast<std::size_t>(e)] == bond.from.component;
    const auto add = [&](const FlatPortRef& end, bool effortIn) {
      out.push_back({end.component, end.port, end.element, end.kind, b, effortIn,
                     derivative.count(end.component) > 0 &&
                         (end.kind == ElementKind::C || end.kind == ElementKind::I)});
    };
    add(bond.from, !fromImposes);
    add(bond.to, fromImposes);
    // a word-model port receives the effort from outside when the imposing end lies outside
    for (std::size_t k = 0; k < bond.ports.size(); ++k) {
      add(bond.ports[k], fromImposes == bond.fromOutside[k]);
    }
  }
  return out;
}

std::vector<AlgebraicLoop> findAlgebraicLoops(const CausalStructure& structure,
                                              const std::vector<std::string>& derivativeStates) {
  const std::vector<std::vector<std::size_t>> rows = causalRows(structure, derivativeStates);
  const std::size_t n = structure.names.size();
  const std::vector<long> matched = maximumMatching(rows, n);
  std::vector<long> equationOf(n, -1);
  for (std::size_t e = 0; e < matched.size(); ++e) {
    if (matched[e] >= 0) equationOf[static_cast<std::size_t>(matched[e])] = static_cast<long>(e);
  }
  // Tarjan's strongly connected components, iterative: unknown u -> the other unknowns of the
  // equation that computes u
  std::vector<long> index(n, -1), low(n, 0);
  std::vector<bool> onStack(n, false);
  std::vector<std::size_t> stack;
  std::vector<std::vector<std::size_t>> blocks;
  long counter = 0;
  struct Frame {
    std::size_t u;
    std::size_t next = 0;
  };
  const auto successors = [&](std::size_t u) -> const std::vector<std::size_t>& {
    static const std::vector<std::size_t> none;
    return equationOf[u] < 0 ? none : rows[static_cast<std::size_t>(equationOf[u])];
  };
  for (std::size_t root = 0; root < n; ++root) {
    if (index[root] >= 0 || equationOf[root] < 0) continue;
    std::vector<Frame> frames{{root}};
    index[root] = low[root] = counter++;
    stack.push_back(root);
    onStack[root] = true;
    while (!frames.empty()) {
      Frame& f = frames.back();
      const std::vector<std::size_t>& next = successors(f.u);
      if (f.next < next.size()) {
        const std::size_t v = next[f.next++];
        if (v == f.u || equationOf[v] < 0) continue;
        if (index[v] < 0) {
          index[v] = low[v] = counter++;
          stack.push_back(v);
          onStack[v] = true;
          frames.push_back({v});
        } else if (onStack[v]) {
          low[f.u] = std::min(low[f.u], index[v]);
        }
        continue;
      }
      const std::size_t u = f.u;
      frames.pop_back();
      if (!frames.empty()) low[frames.back().u] = std::min(low[frames.back().u], low[u]);
      if (low[u] != index[u]) continue;
      std::vector<std::size_t> block;
      std::size_t w = 0;
      do {
        w = stack.back();
        stack.pop_back();
        onStack[w] = false;
        block.push_back(w);
      } while (w != u);
      if (block.size() >= 2) blocks.push_back(std::move(block));
    }
  }
  std::vector<AlgebraicLoop> loops;
  std::vector<std::size_t> first;  // the block's first equation, for a stable order
  for (auto& block : blocks) {
    std::sort(block.begin(), block.end(),
              [&](std::size_t a, std::size_t b) { return equationOf[a] < equationOf[b]; });
    AlgebraicLoop loop;
    for (const std::size_t u : block) {
      loop.unknowns.push_back(structure.names[u]);
      const std::string& c = structure.components[static_cast<std::size_t>(equationOf[u])];
      if (std::find(loop.components.begin(), loop.components.end(), c) == loop.components.end())
        loop.components.push_back(c);
    }
    first.push_back(static_cast<std::size_t>(equationOf[block.front()]));
    loops.push_back(std::move(loop));
  }
  std::vector<std::size_t> order(loops.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (loops[a].unknowns.size() != loops[b].unknowns.size())
      return loops[a].unknowns.size() > loops[b].unknowns.size();
    return first[a] < first[b];
  });
  std::vector<AlgebraicLoop> sorted;
  for (const std::size_t k : order) sorted.push_back(std::move(loops[k]));
  return sorted;
}

}  // namespace bondsim::dae::compiler
