// the compiled model's read-only data: names, slot layout, tapes, events
#pragma once

#include <bondsim/expr/program.h>

#include <cstddef>
#include <string>
#include <vector>

#include "bondsim/dae/compiled_model.h"
#include "bondsim/dae/dae_system.h"
#include "event_lowering.h"

namespace bondsim::dae::compiler {

/// A discrete state with its slots (indices into the slot array) and root functions.
struct CompiledEvent {
  EventKind kind;         ///< what it holds
  std::size_t value;      ///< slot of the held value
  std::size_t low = 0;    ///< Mod: slot of the lower sector bound
  std::size_t high = 0;   ///< Mod: slot of the upper sector bound
  std::size_t band = 0;   ///< sign and relations: slot of the band h around g = 0
  std::size_t firstRoot;  ///< first root function
  std::size_t roots;      ///< number of root functions
  std::size_t argument;   ///< index of a in the argument tape (b follows)
  std::string text;       ///< the operation as written, e.g. "v > 0"
  std::string component;  ///< the component whose equation holds it
};

/// Everything a run needs, index-addressed. Slots: [w (N), w' (N), t, cj, discrete, ipc, live
/// parameters, quadratures, integrators of time alone].
struct CompiledData {
  std::size_t n = 0;                           ///< unknowns N
  std::size_t states = 0;                      ///< differential unknowns (first in w)
  std::vector<std::string> unknownNames;       ///< per unknown
  std::vector<std::string> unknownComponents;  ///< per unknown, the owning component path
  std::vector<std::string> equationNames;      ///< per equation, "Component: what"
  std::vector<double> initial;                 ///< start values / guesses of w
  std::vector<bool> errorControlled;           ///< per unknown: in IDA's error test
  std::vector<UnknownTolerance> tolerances;    ///< per unknown: its own (0: the run's)
  std::size_t timeSlot = 0;                    ///< slot of t
  std::size_t cjSlot = 0;                      ///< slot of cj
  std::size_t discreteBase = 0;                ///< first discrete slot
  std::size_t discreteCount = 0;               ///< number of discrete slots
  std::size_t externalBase = 0;                ///< first ipc slot
  std::vector<std::string> externalNames;      ///< ipc output signals
  std::vector<bool> externalRestarts;          ///< per ipc signal: F or an event reads it
  std::size_t liveBase = 0;                    ///< first live-parameter slot
  std::vector<std::string> liveNames;          ///< live parameters (CompileOptions order)
  std::vector<double> liveInitial;             ///< their values at the start
  std::size_t quadratureBase = 0;              ///< first quadrature slot
  std::vector<std::string> quadratureNames;    ///< integrators with error-control off, apart
  std::vector<double> quadratureInitial;       ///< their start values
  expr::Program quadratureRates;               ///< their rates
  std::vector<std::size_t> quadratureInputs;   ///< unknowns whose w or w' the rates read
  std::size_t signalBase = 0;                  ///< first slot of the integrators of time alone
  std::vector<std::string> signalNames;        ///< integrators whose rate reads t alone
  std::vector<double> signalInitial;           ///< their start values
  expr::Program signalRates;                   ///< their rates g(t), over the one slot t
  bool quadraturesReadSignals = false;         ///< the quadrature rates read one of them
  std::size_t slotCount = 0;                   ///< total slots
  expr::Program residual;                      ///< N outputs
  expr::Program jacobian;                      ///< pattern-order values of dF/dw + cj dF/dw'
  SparsePattern pattern;                       ///< fixed union pattern (CSC)
  expr::Program roots;                         ///< root functions
  expr::Program arguments;                     ///< a, b of every event
  std::vector<CompiledEvent> events;           ///< discrete states
  expr::Program startValues;                   ///< values of states fixed by an algebraic equation
  std::vector<std::size_t> startTargets;       ///< the unknown each startValues output sets
  expr::Program channels;                      ///< display / ipc inputs
  expr::Program outputs;                       ///< named outputs
  expr::Program energy;                        ///< energy columns (ModelInfo::energy)
  std::vector<std::string> channelNames;       ///< CSV order
  std::vector<std::string> outputNames;        ///< CSV order
  ModelInfo info;                              ///< counts and lists
};

}  // namespace bondsim::dae::compiler
