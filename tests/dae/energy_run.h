// compiling a model file of the repository with energy accounting and keeping every row
#pragma once

#include <bondsim/dae/compiled_model.h>
#include <bondsim/dae/simulation.h>

#include <filesystem>
#include <string>
#include <vector>

namespace bondsim::dae::test {

/// Every row of one run of a model file compiled with CompileOptions::energy.
struct EnergyRun {
  ModelInfo info;                            ///< info.energy names the energy columns
  std::vector<std::string> outputNames;      ///< CSV order
  std::vector<double> time;                  ///< per row [s]
  std::vector<std::vector<double>> outputs;  ///< per row, outputNames order
  std::vector<std::vector<double>> energy;   ///< per row, info.energy order [W or J]

  /// Column `name` of the outputs or the energy columns (a test failure and empty if none).
  std::vector<double> column(const std::string& name) const;
};

/// Reads `file` with its library folders, compiles it with energy accounting and runs it with
/// the file's own run settings.
EnergyRun runWithEnergy(const std::filesystem::path& file);

}  // namespace bondsim::dae::test
