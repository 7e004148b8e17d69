#include "bond_causality.h"

#include <bondsim/expr/substitute.h>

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

// per unknown, the component whose equation computes it in the causal matching ("" where none)
std::vector<std::string> computedBy(const CausalStructure& s,
                                    const std::vector<std::string>& derivativeStates) {
  const std::unordered_set<std::string> dependent(derivativeStates.begin(), derivativeStates.end());
  std::vector<std::vector<std::size_t>> rows;
  for (const auto& encoded : s.rows) {
    std::vector<std::size_t> row;
    for (std::size_t c : encoded) {
      const std::size_t j = c / 2;
      const bool derivative = c % 2 == 1;
      // a state is known and its derivative solved for; in derivative causality the reverse
      const bool unknown =
          !s.differential[j] || (dependent.count(s.names[j]) ? !derivative : derivative);
      if (unknown) row.push_back(j);
    }
    rows.push_back(std::move(row));
  }
  const std::vector<long> matched = maximumMatching(rows, s.names.size());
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

}  // namespace bondsim::dae::compiler
