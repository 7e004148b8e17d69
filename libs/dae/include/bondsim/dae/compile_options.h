#pragma once

#include <functional>
#include <map>
#include <string>

#include "bondsim/bondgraph/library.h"
#include "bondsim/bondgraph/model.h"

namespace bondsim::dae {

/// Finds the library definition a word model refers to by name; throws (e.g. bondgraph::ModelError)
/// when there is none. `referrer` is the word-model component that names it.
using DefinitionResolver = std::function<const bondgraph::ComponentDefinition&(
    const std::string& name, const bondgraph::Component& referrer)>;

/// How compileModel turns a bond-graph model into a DAE.
struct CompileOptions {
  /// Remove trivial equations (aliases a = c*b + g(t), explicit a = g(t)) before IDA sees them.
  bool eliminateTrivialEquations = true;
  /// Take what only feeds outputs out of the simultaneous solve: algebraic unknowns that one
  /// linear equation gives and nothing else uses become explicit; states only outputs use
  /// stay in IDA, without error control when their rate jumps.
  bool partitionOutputs = true;
  /// Reduce a structural index of 2 (storage elements in derivative causality) to 1 by
  /// differentiating the hidden constraints, with dummy derivatives (docs/modelling-semantics.md).
  bool reduceIndex = true;
  /// Account for energy (docs/energy.md): every component's power, the energy each storage
  /// element stores, each resistor dissipates and each source supplies, integrated as
  /// quadratures, and the balance residual; they fill OutputRow::energy.
  bool energy = false;
  /// Parameter overrides (`--set NAME=VALUE`): a top-document name such as "m", or a dotted
  /// path such as "Chassis.m" for a parameter inside component Chassis. Unknown names are errors.
  std::map<std::string, double> parameterOverrides;
  /// Live parameters (names as parameterOverrides takes them): compiled as runtime slots, not
  /// folded into the tapes, so that ModelDae::setLiveParameter changes one during a run without a
  /// recompile (the solver restarts there, docs/modelling-semantics.md "Live parameters"). A
  /// parameter that fixes a number before the run (a start value, a tolerance) or that index
  /// reduction differentiates is refused with an error naming it. Unknown names are errors.
  std::vector<std::string> liveParameters;
  /// Library look-up for word models with a `reference`; may be empty when none is used.
  DefinitionResolver resolver;
};

/// A resolver over a bondgraph::Library (which must outlive it); errors point at `file` and the
/// referring component's line. Inline, so only its users link Library.
inline DefinitionResolver libraryResolver(const bondgraph::Library& library, std::string file) {
  return [&library, file = std::move(file)](
             const std::string& name,
             const bondgraph::Component& referrer) -> const bondgraph::ComponentDefinition& {
    return library.find(name, file, referrer.line, "<component name=\"" + referrer.name + "\">");
  };
}

}  // namespace bondsim::dae
