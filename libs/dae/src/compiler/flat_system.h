// the flat equation system produced by flattening, before and after elimination
#pragma once

#include <bondsim/bondgraph/element_kind.h>
#include <bondsim/bondgraph/model_error.h>
#include <bondsim/expr/expr.h>

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "bondsim/dae/compiled_model.h"
#include "compile_failure.h"

namespace bondsim::dae::compiler {

/// One scalar unknown of the flat system.
struct FlatUnknown {
  std::string name;                ///< hierarchical, e.g. "Chassis.C1.q"
  std::string component;           ///< owning component path
  bool differential = false;       ///< a state x (its derivative appears)
  double initial = 0.0;            ///< start value (guess for algebraic unknowns)
  bool guessed = false;            ///< algebraic, with a start guess from a *_start property
  bool errorControlled = true;     ///< false: an integrator with error-control="off"
  double relativeTolerance = 0.0;  ///< a state's own rtol (property `rtol`); 0: the run's
  double absoluteTolerance = 0.0;  ///< a state's own atol (property `atol`); 0: the run's
};

/// One scalar equation residual = 0.
struct FlatEquation {
  expr::Expr residual;        ///< in unknowns, their derivatives (name + "'"), t and slots
  std::string component;      ///< owning component path
  std::string what;           ///< e.g. "sum of flows"
  bool differential = false;  ///< x' - z = 0
  Origin origin;              ///< the element that made it, for messages
};

/// A display or ipc input channel.
struct FlatChannel {
  std::string shortName;  ///< "Display.port"
  std::string fullName;   ///< "Path.Display.port"
  expr::Expr value;       ///< the recorded signal
};

/// A differentiator's output y = du/dt, written with the placeholder variable "ddt:u" until
/// u is known as a function of time and states.
struct FlatDerivative {
  std::string placeholder;  ///< "ddt:" + input signal name
  std::string input;        ///< the differentiated signal u
  std::string component;    ///< the differentiator's path
};

/// One port element at an end of a power bond, or passed by it.
struct FlatPortRef {
  std::string component;  ///< component path, e.g. "Chassis.J1" (a word model's own path too)
  std::string port;       ///< port name
  int element = 0;        ///< element of a vector port
  bondgraph::ElementKind kind = bondgraph::ElementKind::Word;  ///< the component's kind
};

/// A scalar power bond from the elementary component whose port points out (`from`) to the one
/// whose port points in (`to`), through any number of word-model ports.
struct FlatBond {
  std::string effort;              ///< its effort unknown
  FlatPortRef from, to;            ///< the elementary ends
  std::vector<FlatPortRef> ports;  ///< the word-model ports it passes, from `from` on
  std::vector<bool> fromOutside;   ///< per passed port: `from` lies outside that word model
  std::string flow;                ///< its flow unknown
};

/// The flat model: unknowns, equations and everything named for outputs.
struct FlatSystem {
  std::vector<FlatUnknown> unknowns;                ///< in creation order
  std::vector<FlatEquation> equations;              ///< in creation order
  std::map<std::string, expr::Expr> names;          ///< hierarchical name -> expression (outputs)
  std::vector<FlatChannel> channels;                ///< display / ipc inputs
  std::vector<std::string> externals;               ///< ipc output signal slots, value 0 at start
  std::vector<std::string> liveParameters;          ///< live parameters, CompileOptions order
  std::vector<ParameterValue> parameters;           ///< resolved parameters
  std::vector<FlatDerivative> derivatives;          ///< differentiator placeholders
  std::vector<FlatBond> bonds;                      ///< every scalar power bond
  std::map<std::string, std::size_t> unknownIndex;  ///< name -> index in unknowns

  /// Adds an unknown and returns its variable.
  expr::Expr addUnknown(const std::string& name, const std::string& component) {
    if (!unknownIndex.emplace(name, unknowns.size()).second) {
      throw bondgraph::ModelError("", 0, "<component name=\"" + component + "\">",
                                  "two variables are named '" + name + "' (rename a port)");
    }
    unknowns.push_back({name, component, false, 0.0});
    return expr::Expr::variable(name);
  }
  /// Makes unknown `name` a differential state starting at `initial`.
  void makeState(const std::string& name, double initial) {
    FlatUnknown& u = unknowns.at(unknownIndex.at(name));
    u.differential = true;
    u.initial = initial;
  }
  /// Adds residual = 0.
  void addEquation(expr::Expr residual, const std::string& component, std::string what,
                   bool differential = false, Origin origin = {}) {
    equations.push_back(
        {std::move(residual), component, std::move(what), differential, std::move(origin)});
  }
};

/// Name of the runtime slot of live parameter `name` (CompileOptions::liveParameters).
inline std::string liveSlotName(const std::string& name) {
  return "par:" + name;
}

/// True if `variable` is the slot of a live parameter.
inline bool isLiveSlot(const std::string& variable) {
  return variable.rfind("par:", 0) == 0;
}

/// Name of the derivative slot of state `name`.
inline std::string derivativeName(const std::string& name) {
  return name + "'";
}

}  // namespace bondsim::dae::compiler
