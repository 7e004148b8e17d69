// structural index reduction: Pantelides' algorithm finds the equations that hidden constraints
// need differentiated, dummy derivatives (Mattsson and Soderlind 1993) keep the system square
#pragma once

#include <bondsim/expr/expr.h>

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "flat_system.h"
#include "trivial_elimination.h"

namespace bondsim::dae::compiler {

/// What index reduction did, for `bondsim-cli info` and the run report.
struct IndexReduction {
  std::size_t index = 1;  ///< structural index before reduction (1: none, 0: not analysed)
  std::vector<std::string> differentiated;   ///< "Component: what" of each differentiated row
  std::vector<std::string> dummyStates;      ///< states whose derivative became a dummy der(x)
  std::vector<std::string> dummyComponents;  ///< their components: storage in derivative causality
};

/// The name of the dummy derivative of unknown `name`: "der(name)".
std::string dummyDerivativeName(const std::string& name);

/// Reduces the structural index of the reduced system to 1. Pantelides' algorithm runs on the
/// rows' incidence (x' is one level above x); every row it differentiates gets its symbolic
/// time derivative appended (held modes, parameters and ipc inputs are constant in between
/// events), each algebraic unknown y that appears differentiated gets an algebraic unknown
/// der(y), and as many states as constraints leave the states: their x' becomes der(x), an
/// algebraic unknown (the choice prefers a constant, then a large coefficient at the start
/// values). `lowered` (per reduced equation, events lowered), `names` (per reduced unknown) and
/// `states` are rebuilt, states first; `sys` gains the new unknowns and equations. `direct`
/// resolves held modes to their direct values, to evaluate coefficients at the start. Throws
/// bondgraph::ModelError naming the rows when the index is above 2 or no choice of states is
/// regular. With `enabled` false nothing changes.
IndexReduction reduceIndex(FlatSystem& sys, ReducedSystem& reduced,
                           std::vector<expr::Expr>& lowered, std::vector<std::string>& names,
                           std::size_t& states,
                           const std::function<expr::Expr(const expr::Expr&)>& direct,
                           bool enabled = true);

}  // namespace bondsim::dae::compiler
