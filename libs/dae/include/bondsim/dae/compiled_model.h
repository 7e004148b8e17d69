#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "bondsim/bondgraph/element_kind.h"
#include "bondsim/bondgraph/model.h"
#include "bondsim/dae/compile_options.h"
#include "bondsim/dae/sparse_pattern.h"

namespace bondsim::dae {

namespace compiler {
struct CompiledData;
}

/// A parameter after resolution: hierarchical name, final value and units.
struct ParameterValue {
  std::string name;   ///< e.g. "m" (top document) or "Chassis.m"
  double value;       ///< final value after overrides
  std::string units;  ///< free units text as written
};

/// A differential state of the compiled model.
struct StateInfo {
  std::string name;       ///< hierarchical name, e.g. "Chassis.Mass.p"
  std::string component;  ///< component path that owns it
  double initialValue;    ///< value at the start time
};

/// Time and work of one compiler pass (`bondsim-cli info --timings`).
struct PassTiming {
  std::string name;      ///< e.g. "flatten", "eliminate trivial equations"
  double seconds = 0.0;  ///< wall time of the pass [s]
  long long work = 0;    ///< expression nodes walked plus matching entries read (machine-free)
};

/// The causality of a power bond at one port element: which end imposes the effort, i.e. where
/// the bond's causal stroke is drawn.
struct PortCausality {
  std::string component;  ///< component path, e.g. "Chassis.J1" (a word model's own path too)
  std::string port;       ///< port name
  int element = 0;        ///< element of a vector port
  bondgraph::ElementKind kind = bondgraph::ElementKind::Word;  ///< the component's kind
  std::size_t bond = 0;     ///< the scalar bond (entries of one bond share it)
  bool effortIn = false;    ///< the effort is imposed on the component here: the stroke's end
  bool derivative = false;  ///< the component is a storage element in derivative causality
};

/// An algebraic loop: unknowns that the causal assignment cannot compute one after another, so
/// that their equations are solved together (a strongly connected block of the equations with
/// every state known), e.g. resistors whose causality no source or storage decides.
struct AlgebraicLoop {
  std::vector<std::string> components;  ///< the components whose equations form it, in order
  std::vector<std::string> unknowns;    ///< the unknowns solved together
};

/// What an energy column holds (CompileOptions::energy, docs/energy.md).
enum class EnergyRole {
  Power,       ///< "<component>.P": power into the component, sum of its signed port powers [W]
  Stored,      ///< "<C or I>.E_stored": integral of its power since the start [J]
  Dissipated,  ///< "<R>.E_diss": integral of its power [J]
  Supplied,    ///< "<SE or SF>.E_supplied": integral of the power it gives out [J]
  Net,         ///< "<TF, GY, 0 or 1>.E_net": integral of its power, 0 when it conserves [J]
  Throughput,  ///< "<component>.E_through": integral of the sum of |e f| over its ports [J]
  BondFlow,    ///< "bond<k>.E_abs": integral of |e f| of scalar bond k [J]
  Total,       ///< "energy.stored", ".supplied", ".dissipated", ".throughput", ".residual" [J]
};

/// One energy column of a run (OutputRow::energy, `bondsim-cli run --energy`).
struct EnergyColumn {
  std::string name;                     ///< e.g. "Rlc.C1.E_stored", "energy.residual"
  std::string component;                ///< component path ("" for totals and bonds)
  EnergyRole role = EnergyRole::Total;  ///< what it holds
  bondgraph::ElementKind kind = bondgraph::ElementKind::Word;  ///< the component's kind
  long bond = -1;  ///< BondFlow: the scalar bond (PortCausality::bond), else -1
};

/// Counts and lists for `bondsim-cli info`.
struct ModelInfo {
  std::size_t differentialEquations = 0;       ///< n: states seen by IDA
  std::size_t algebraicEquations = 0;          ///< m: algebraic equations seen by IDA
  std::size_t equationsBeforeElimination = 0;  ///< size of the flat system before elimination
  std::size_t eliminatedVariables = 0;         ///< unknowns removed by trivial-equation elimination
  std::size_t jacobianNonZeros = 0;            ///< entries of the fixed sparse pattern
  std::size_t eventFunctions = 0;              ///< root functions watched for discontinuities
  std::size_t explicitEquations = 0;   ///< output-only algebraic equations solved explicitly
  std::size_t quadratures = 0;         ///< of those, integrated apart from IDA's unknowns
  std::size_t uncontrolledStates = 0;  ///< output-only states with jumping rates, no error test
  std::size_t untestedAlgebraics = 0;  ///< algebraic unknowns with kinks, out of the error test
  std::size_t timeSignals = 0;         ///< integrators of time alone, integrated apart from IDA
  std::size_t structuralIndex =
      1;  ///< before index reduction (1: nothing differentiated, 0: reduction off)
  std::vector<std::string> differentiatedEquations;  ///< "Component: what", differentiated once
  std::vector<std::string> dummyDerivatives;         ///< states whose derivative became algebraic
  std::vector<std::string> derivativeCausality;      ///< their components (derivative causality)
  std::string sizeReport;                            ///< "n differential + m algebraic equations"
  std::string flatSizeReport;                        ///< the same before elimination
  std::vector<StateInfo> states;                     ///< the differential states
  std::vector<StateInfo> startGuesses;        ///< algebraic unknowns of IDA with a *_start guess
  std::vector<std::string> channels;          ///< display / ipc channel names, CSV order
  std::vector<std::string> outputs;           ///< named outputs, CSV order
  std::vector<ParameterValue> parameters;     ///< every parameter with its final value
  std::vector<std::string> liveParameters;    ///< CompileOptions::liveParameters, runtime slots
  std::vector<PassTiming> passes;             ///< the compiler's passes, in order
  std::vector<PortCausality> causality;       ///< both ends (and word-model ports) of every bond
  std::vector<AlgebraicLoop> algebraicLoops;  ///< on the system as flattened, largest first
  std::vector<EnergyColumn> energy;           ///< OutputRow::energy order; empty without the option
};

/// The flat, read-only, index-addressed DAE compiled from a bond-graph model: unknowns
/// w = [x; algebraic], equations [x' - z = 0; f(x, y, t) = 0], compiled residual, Jacobian,
/// root and output tapes. Runtime data lives apart, in ModelDae.
class CompiledModel {
 public:
  /// Wraps compiled data (made by compileModel).
  explicit CompiledModel(std::shared_ptr<const compiler::CompiledData> data);
  /// Number of unknowns N seen by IDA.
  std::size_t size() const;
  /// Number of differential unknowns n (the first n entries of w).
  std::size_t stateCount() const;
  /// Hierarchical name of unknown i.
  const std::string& unknownName(std::size_t i) const;
  /// Path of the component that owns unknown i, e.g. "Chassis.J1".
  const std::string& unknownComponent(std::size_t i) const;
  /// Readable description of equation i, naming its component, e.g. "J1: sum of flows".
  const std::string& equationName(std::size_t i) const;
  /// "n differential + m algebraic equations".
  std::string sizeReport() const;
  /// Counts, states, channels, outputs and parameters.
  ModelInfo info() const;
  /// Display / ipc channel names ("XY.x", hierarchical where short names clash).
  const std::vector<std::string>& channelNames() const;
  /// Named outputs, in model order.
  const std::vector<std::string>& outputNames() const;
  /// The fixed Jacobian pattern (CSC).
  const SparsePattern& jacobianPattern() const;
  /// Internal data, for ModelDae.
  const compiler::CompiledData& data() const { return *data_; }

 private:
  std::shared_ptr<const compiler::CompiledData> data_;
};

/// Flattens `model` (hierarchy, parameters, bonds and signals), generates the equations, lowers
/// discontinuities to events, eliminates trivial equations, checks the structure and compiles the
/// tapes. Throws bondgraph::ModelError naming the component path, port, property or name.
CompiledModel compileModel(const bondgraph::Model& model, const CompileOptions& options = {});

}  // namespace bondsim::dae
