#include "energy_run.h"

#include <bondsim/bondgraph/library.h>
#include <bondsim/bondgraph/model_io.h>
#include <gtest/gtest.h>

#include <algorithm>

namespace bondsim::dae::test {

std::vector<double> EnergyRun::column(const std::string& name) const {
  const auto out = std::find(outputNames.begin(), outputNames.end(), name);
  const auto e = std::find_if(info.energy.begin(), info.energy.end(),
                              [&](const EnergyColumn& c) { return c.name == name; });
  std::vector<double> values;
  if (out == outputNames.end() && e == info.energy.end()) {
    ADD_FAILURE() << "no column '" << name << "'";
    return values;
  }
  for (std::size_t r = 0; r < time.size(); ++r) {
    values.push_back(out != outputNames.end()
                         ? outputs[r][static_cast<std::size_t>(out - outputNames.begin())]
                         : energy[r][static_cast<std::size_t>(e - info.energy.begin())]);
  }
  return values;
}

EnergyRun runWithEnergy(const std::filesystem::path& file) {
  const bondgraph::Model model = bondgraph::readModelFile(file);
  const bondgraph::Library library = bondgraph::Library::forModel(model);
  CompileOptions options;
  options.energy = true;
  options.resolver = libraryResolver(library, model.sourceFile);
  const CompiledModel compiled = compileModel(model, options);
  EnergyRun run;
  run.info = compiled.info();
  run.outputNames = compiled.outputNames();
  simulate(compiled, solverOptionsFor(model), [&](const OutputRow& row) {
    run.time.push_back(row.time);
    run.outputs.push_back(row.outputs);
    run.energy.push_back(row.energy);
    return true;
  });
  return run;
}

}  // namespace bondsim::dae::test
