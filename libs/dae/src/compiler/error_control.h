// which unknowns IDA's local error test may judge: algebraic values with kinks leave it
#pragma once

#include <bondsim/expr/expr.h>
#include <bondsim/expr/substitute.h>

#include <cstddef>
#include <set>
#include <string>
#include <vector>

namespace bondsim::dae::compiler {

/// The algebraic unknowns that leave IDA's local error test, and how to compute each from the
/// others (IDA's interpolating polynomial does not follow an untested unknown).
struct UntestedAlgebraics {
  std::vector<bool> marked;   ///< per unknown (N): true when it leaves the test
  expr::Substitution values;  ///< each marked unknown -> its value in the tested ones
};

/// Marks every algebraic unknown whose value may have a kink or an unbounded slope in time: the
/// u of an algebraic row u - g = 0 whose g has abs, sqrt, a power below 1 or a mode in
/// `switchedSlots`; and, from one with an unbounded slope (sqrt, a power below 1), every
/// algebraic unknown solved (on the matching of the algebraic rows) from a row that reads a
/// marked one and is linear in it with a constant coefficient: the aliases of an orifice flow at
/// the junctions. `residuals` has N rows, the first `states` differential; `unknowns` names the N
/// unknowns. The values are closed over each other; an algebraic loop among them stays tested.
UntestedAlgebraics untestedAlgebraics(const std::vector<expr::Expr>& residuals, std::size_t states,
                                      const std::vector<std::string>& unknowns,
                                      const std::set<std::string>& switchedSlots);

}  // namespace bondsim::dae::compiler
