#pragma once

// the energy balance of a run from its energy columns (docs/energy.md)

#include <string>
#include <vector>

#include "bondsim/dae/compiled_model.h"

namespace bondsim::dae {

/// A junction, TF or GY whose port powers do not sum to zero over the run.
struct NonConservative {
  std::string component;  ///< its path, e.g. "Drive.TF1"
  double net = 0.0;       ///< integral of the power into it [J]
  double through = 0.0;   ///< integral of the sum of |e f| over its ports [J]
};

/// The totals of one row of energy columns and the components that break the balance.
struct EnergyBalance {
  double stored = 0.0;      ///< energy.stored: change of the energy in every C and I [J]
  double supplied = 0.0;    ///< energy.supplied: given out by every SE and SF [J]
  double dissipated = 0.0;  ///< energy.dissipated: taken by every R [J]
  double throughput = 0.0;  ///< energy.throughput: sum of |e f| integrated over the bonds of
                            ///< every storage element, resistor and source [J]
  double residual = 0.0;    ///< energy.residual = stored - supplied + dissipated [J]
  std::vector<NonConservative> nonConservative;  ///< those with |net| > tolerance * through
  /// |residual| / throughput (0 when nothing flowed).
  double relative() const;
};

/// The balance at one row (OutputRow::energy) of a model compiled with CompileOptions::energy;
/// a junction, TF or GY is named when |E_net| > tolerance * E_through (a modulated TF, whose
/// modulus moves along IDA's polynomial between steps, loses about 1e-6 of what it passes).
/// Throws std::invalid_argument when the row and the columns differ in length.
EnergyBalance energyBalance(const std::vector<EnergyColumn>& columns,
                            const std::vector<double>& row, double tolerance = 1e-4);

/// One line: "energy: residual R J of T J that flowed (relative r); supplied S J, dissipated
/// D J, stored E J", and per non-conservative component "; TF1 does not conserve power: ...".
std::string describeBalance(const EnergyBalance& balance);

/// Per scalar bond (PortCausality::bond), its mean |e f| over a run of `duration` seconds from
/// the BondFlow columns of `row` [W]; `bonds` long, 0 where no column holds it.
std::vector<double> meanBondPower(const std::vector<EnergyColumn>& columns,
                                  const std::vector<double>& row, double duration,
                                  std::size_t bonds);

}  // namespace bondsim::dae
