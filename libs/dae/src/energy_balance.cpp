#include "bondsim/dae/energy_balance.h"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace bondsim::dae {

namespace {

// six significant digits, '.' as the decimal point in every locale
std::string formatNumber(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, value, std::chars_format::general, 6);
  return std::string(text, end.ptr);
}

}  // namespace

double EnergyBalance::relative() const {
  return throughput > 0.0 ? std::abs(residual) / throughput : 0.0;
}

EnergyBalance energyBalance(const std::vector<EnergyColumn>& columns,
                            const std::vector<double>& row, double tolerance) {
  if (row.size() != columns.size()) {
    throw std::invalid_argument("energy row has " + std::to_string(row.size()) + " values for " +
                                std::to_string(columns.size()) + " columns");
  }
  EnergyBalance b;
  std::vector<double> net(columns.size(), 0.0);
  for (std::size_t i = 0; i < columns.size(); ++i) {
    const EnergyColumn& c = columns[i];
    if (c.role == EnergyRole::Net) {
      b.nonConservative.push_back({c.component, row[i], 0.0});
    } else if (c.role == EnergyRole::Throughput && !b.nonConservative.empty() &&
               b.nonConservative.back().component == c.component) {
      b.nonConservative.back().through = row[i];
    } else if (c.role == EnergyRole::Total) {
      if (c.name == "energy.stored") b.stored = row[i];
      if (c.name == "energy.supplied") b.supplied = row[i];
      if (c.name == "energy.dissipated") b.dissipated = row[i];
      if (c.name == "energy.throughput") b.throughput = row[i];
      if (c.name == "energy.residual") b.residual = row[i];
    }
  }
  std::erase_if(b.nonConservative, [tolerance](const NonConservative& n) {
    return std::abs(n.net) <= tolerance * n.through;  // a NaN is named
  });
  return b;
}

std::string describeBalance(const EnergyBalance& b) {
  std::string s = "energy: residual " + formatNumber(b.residual) + " J of " +
                  formatNumber(b.throughput) + " J that flowed (relative " +
                  formatNumber(b.relative()) + "); supplied " + formatNumber(b.supplied) +
                  " J, dissipated " + formatNumber(b.dissipated) + " J, stored " +
                  formatNumber(b.stored) + " J";
  for (const auto& n : b.nonConservative) {
    s += "; " + n.component + " does not conserve power: " + formatNumber(n.net) +
         " J went into it of " + formatNumber(n.through) + " J through its ports";
  }
  return s;
}

std::vector<double> meanBondPower(const std::vector<EnergyColumn>& columns,
                                  const std::vector<double>& row, double duration,
                                  std::size_t bonds) {
  std::vector<double> mean(bonds, 0.0);
  for (std::size_t i = 0; i < columns.size() && i < row.size(); ++i) {
    const EnergyColumn& c = columns[i];
    if (c.role != EnergyRole::BondFlow || c.bond < 0) continue;
    const auto k = static_cast<std::size_t>(c.bond);
    if (k < bonds && duration > 0.0) mean[k] = row[i] / duration;
  }
  return mean;
}

}  // namespace bondsim::dae
