// energy accounting: every component's power from the bonds' efforts and flows, the energy
// integrals to take as quadratures, and the balance residual (docs/energy.md)
#pragma once

#include <bondsim/expr/expr.h>

#include <string>
#include <vector>

#include "bondsim/dae/compiled_model.h"
#include "flat_system.h"

namespace bondsim::dae::compiler {

/// The energy columns of a flat system, in flat terms.
struct EnergyAccount {
  std::vector<std::string> quadratureNames;  ///< "energy:" + column name, each 0 at the start [J]
  std::vector<expr::Expr> rates;             ///< their rates, in the flat unknowns [W]
  std::vector<EnergyColumn> columns;         ///< ModelInfo::energy
  std::vector<expr::Expr> values;            ///< per column, in flat unknowns and quadratures
};

/// The account of the scalar bonds of `sys`: bond k carries P = e f from `from` to `to`, so it
/// counts +P into `to` and -P into `from`. Per elementary component with a bond: its power, and
/// one quadrature of it (stored, dissipated, supplied = minus it, or the net of a junction, TF or
/// GY); per bond the quadrature of |P|; the totals and the residual
/// stored - supplied + dissipated.
EnergyAccount energyAccount(const FlatSystem& sys);

}  // namespace bondsim::dae::compiler
