// output partition: the part of the reduced system that only feeds outputs is taken out of the
// simultaneous solve; its algebraic unknowns become explicit expressions
#pragma once

#include <bondsim/expr/expr.h>
#include <bondsim/expr/substitute.h>

#include <cstddef>
#include <string>
#include <vector>

namespace bondsim::dae::compiler {

/// Which unknowns and equations of the reduced system IDA still has to solve together.
struct OutputPartition {
  std::vector<bool> keptEquation;        ///< per residual: still solved by IDA
  std::vector<bool> outputState;         ///< per rate equation: its state only feeds outputs
  std::vector<std::size_t> stateOfRate;  ///< per rate equation with outputState, its state
  expr::Substitution explicitValues;     ///< peeled algebraic unknown -> value in IDA's unknowns
  expr::Substitution explicitLowered;    ///< the same from the residuals with events lowered
  std::size_t explicitCount = 0;         ///< algebraic unknowns made explicit
};

/// Peels, from the sinks up, algebraic unknowns used by one equation only that is linear in
/// them, and states used by their own rate only (and by peeled equations). `residuals` are the
/// unlowered residuals, the `states` rate equations first (each names one state's derivative);
/// `lowered` the same with events lowered. With `enabled` false nothing is peeled.
OutputPartition partitionOutputs(const std::vector<std::string>& unknownNames, std::size_t states,
                                 const std::vector<expr::Expr>& residuals,
                                 const std::vector<expr::Expr>& lowered, bool enabled = true);

}  // namespace bondsim::dae::compiler
