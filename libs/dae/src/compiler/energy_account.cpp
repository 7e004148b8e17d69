#include "energy_account.h"

#include <bondsim/expr/operators.h>
#include <bondsim/expr/simplify.h>

#include <map>

namespace bondsim::dae::compiler {

namespace {

using bondgraph::ElementKind;
using expr::Expr;

struct Component {
  std::string path;
  ElementKind kind;
  Expr power = Expr::constant(0.0);  // into it [W]
  std::vector<std::size_t> bonds;    // its bonds
};

EnergyRole roleOf(ElementKind kind) {
  switch (kind) {
    case ElementKind::C:
    case ElementKind::I:
      return EnergyRole::Stored;
    case ElementKind::R:
      return EnergyRole::Dissipated;
    case ElementKind::SE:
    case ElementKind::SF:
      return EnergyRole::Supplied;
    default:
      return EnergyRole::Net;
  }
}

const char* suffixOf(EnergyRole role) {
  switch (role) {
    case EnergyRole::Stored:
      return ".E_stored";
    case EnergyRole::Dissipated:
      return ".E_diss";
    case EnergyRole::Supplied:
      return ".E_supplied";
    default:
      return ".E_net";
  }
}

Expr sum(const std::vector<Expr>& terms) {
  Expr s = Expr::constant(0.0);
  for (const Expr& t : terms) s = s + t;
  return expr::simplify(s);
}

}  // namespace

EnergyAccount energyAccount(const FlatSystem& sys) {
  EnergyAccount account;
  std::vector<Component> components;
  std::map<std::string, std::size_t> indexOf;
  const auto component = [&](const FlatPortRef& end) -> Component& {
    const auto [it, added] = indexOf.emplace(end.component, components.size());
    if (added) components.push_back({end.component, end.kind, Expr::constant(0.0), {}});
    return components[it->second];
  };
  const auto quadrature = [&](EnergyColumn column, Expr rate) {
    account.quadratureNames.push_back("energy:" + column.name);
    account.rates.push_back(expr::simplify(rate));
    account.values.push_back(Expr::variable(account.quadratureNames.back()));
    account.columns.push_back(std::move(column));
  };
  // per bond: |P| integrated; its ends take +P (to) and -P (from)
  std::vector<Expr> bondFlow;
  for (std::size_t k = 0; k < sys.bonds.size(); ++k) {
    const FlatBond& b = sys.bonds[k];
    const Expr p = Expr::variable(b.effort) * Expr::variable(b.flow);
    Component& to = component(b.to);
    to.power = to.power + p;
    to.bonds.push_back(k);
    Component& from = component(b.from);
    from.power = from.power - p;
    from.bonds.push_back(k);
    quadrature({"bond" + std::to_string(k) + ".E_abs", "", EnergyRole::BondFlow, ElementKind::Word,
                static_cast<long>(k)},
               expr::apply(expr::Op::Abs, {p}));
    bondFlow.push_back(account.values.back());
  }
  std::vector<Expr> stored, supplied, dissipated, throughput;
  std::vector<bool> counted(sys.bonds.size(), false);
  for (const Component& c : components) {
    const EnergyRole role = roleOf(c.kind);
    account.columns.push_back({c.path + ".P", c.path, EnergyRole::Power, c.kind, -1});
    account.values.push_back(expr::simplify(c.power));
    quadrature({c.path + suffixOf(role), c.path, role, c.kind, -1},
               role == EnergyRole::Supplied ? -c.power : c.power);
    const Expr integral = account.values.back();
    std::vector<Expr> own;
    for (const std::size_t k : c.bonds) own.push_back(bondFlow[k]);
    if (role == EnergyRole::Net) {
      account.columns.push_back(
          {c.path + ".E_through", c.path, EnergyRole::Throughput, c.kind, -1});
      account.values.push_back(sum(own));
      continue;
    }
    (role == EnergyRole::Stored     ? stored
     : role == EnergyRole::Supplied ? supplied
                                    : dissipated)
        .push_back(integral);
    // the energy that flows through: every bond at a storage element, resistor or source once
    for (const std::size_t k : c.bonds) {
      if (!counted[k]) throughput.push_back(bondFlow[k]);
      counted[k] = true;
    }
  }
  const Expr totalStored = sum(stored), totalSupplied = sum(supplied);
  const Expr totalDissipated = sum(dissipated);
  const auto total = [&](const char* name, Expr value) {
    account.columns.push_back({name, "", EnergyRole::Total, ElementKind::Word, -1});
    account.values.push_back(expr::simplify(value));
  };
  total("energy.stored", totalStored);
  total("energy.supplied", totalSupplied);
  total("energy.dissipated", totalDissipated);
  total("energy.throughput", sum(throughput));
  total("energy.residual", totalStored - totalSupplied + totalDissipated);
  return account;
}

}  // namespace bondsim::dae::compiler
