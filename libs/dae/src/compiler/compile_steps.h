// the compiler's steps between flattening and the tapes: outputs, derivatives, structure, Jacobian
#pragma once

#include <bondsim/expr/expr.h>
#include <bondsim/expr/slot_map.h>
#include <bondsim/expr/substitute.h>

#include <string>
#include <vector>

#include "compiled_data.h"
#include "flat_system.h"
#include "structural_analysis.h"

namespace bondsim::dae::compiler {

/// The model's named outputs as expressions over the flat names (t and parameters included).
std::vector<expr::Expr> resolveOutputs(const bondgraph::Model& model, const FlatSystem& sys);

/// The incidence of residuals on unknowns (a derivative x' counts for x).
Incidence incidence(const std::vector<expr::Expr>& residuals, std::vector<std::string> eqNames,
                    const std::vector<std::string>& unknowns);

/// Throws bondgraph::ModelError naming the over- and under-determined parts, if any; it points
/// at the element of the first such equation when `origins` (per equation) knows its line.
void checkStructure(const Incidence& inc, const bondgraph::Model& model,
                    const std::vector<Origin>& origins = {});

/// Compiles dF/dw + cj dF/dw' into d.pattern (CSC) and d.jacobian.
void compileJacobian(CompiledData& d, const std::vector<expr::Expr>& residuals,
                     const expr::SlotMap& slots);

/// Each differentiator placeholder ddt:u replaced by du/dt, u solved for time and states.
expr::Substitution resolveDerivatives(const FlatSystem& sys, const bondgraph::Model& model);

}  // namespace bondsim::dae::compiler
