#include "robotino_run.h"

#include <bondsim/bondgraph/model_io.h>

namespace bondsim::models::test {

LoadedModel loadModel(const std::filesystem::path& file) {
  LoadedModel loaded;
  loaded.model = bondgraph::readModelFile(file);
  loaded.library = std::make_unique<bondgraph::Library>(bondgraph::Library::forModel(loaded.model));
  return loaded;
}

dae::CompiledModel compileLoaded(const LoadedModel& loaded, bool eliminate) {
  dae::CompileOptions options;
  options.eliminateTrivialEquations = eliminate;
  options.partitionOutputs = eliminate;
  const bondgraph::Library* library = loaded.library.get();
  const std::string file = loaded.model.sourceFile;
  options.resolver = [library, file](const std::string& name, const bondgraph::Component& referrer)
      -> const bondgraph::ComponentDefinition& {
    return library->find(name, file, referrer.line, "<component name=\"" + referrer.name + "\">");
  };
  return dae::compileModel(loaded.model, options);
}

dae::SolverOptions paperRunOptions() {
  dae::SolverOptions options;
  options.endTime = 50.0;
  options.outputInterval = 0.02;
  options.maxStep = 0.02;
  options.relativeTolerance = 1e-6;
  options.absoluteTolerance = 1e-6;
  return options;
}

RunTrace runTrace(const dae::CompiledModel& model, const dae::SolverOptions& options) {
  RunTrace trace;
  trace.result = dae::simulate(model, options, [&](const dae::OutputRow& row) {
    trace.time.push_back(row.time);
    trace.outputs.push_back(row.outputs);
    return true;
  });
  return trace;
}

}  // namespace bondsim::models::test
