#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "bondsim/bondgraph/library.h"
#include "bondsim/bondgraph/model.h"
#include "bondsim/dae/compiled_model.h"
#include "document_path.h"

namespace bondsim::modeller {

/// One Build error with where it points in the model.
struct BuildError {
  std::string text;       ///< in the user's words: "[file:line: ]port p of A.B is not connected"
  std::string file;       ///< file named by the error
  int line = 0;           ///< 1-based line, 0 unknown
  DocumentPath document;  ///< document holding the offending component
  std::string component;  ///< the component ("" when the error names none)
  std::string port;       ///< the port named in the message, if any
};

/// The outcome of a Build.
struct BuildResult {
  std::shared_ptr<const dae::CompiledModel> compiled;  ///< set on success
  std::string sizeReport;                              ///< "n differential + m algebraic equations"
  std::vector<BuildError> errors;                      ///< why it failed (empty on success)
};

/// The compile options for `model`: library references resolved in its library folders.
dae::CompileOptions compileOptionsFor(const bondgraph::Model& model,
                                      std::shared_ptr<bondgraph::Library>& library);
/// Checks library references and compiles `model` (safe to call in a worker thread on a copy);
/// with `energy` it accounts for energy (CompileOptions::energy, docs/energy.md); `live` are
/// the live parameters (CompileOptions::liveParameters).
BuildResult buildModel(const bondgraph::Model& model, bool energy = false,
                       const std::vector<std::string>& live = {});
/// Splits a ModelError's element text (`<component name="A.B.C">`) and message into the
/// document, component and port it names, and words it for the Build list: "file:line: "
/// first only when the model has a file, the component by its dotted name, and a port's
/// element only for vector ports ("port p of A.B", "port v[1] of A"), as `dimensionOf` tells
/// (0 when unknown).
BuildError locateError(const std::string& file, int line, const std::string& element,
                       const std::string& message,
                       const std::function<int(const BuildError&)>& dimensionOf = {});

}  // namespace bondsim::modeller
