// the choice of dummy derivatives: which states leave the states after index reduction
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

namespace bondsim::dae::compiler {

/// The partial derivatives of the d differentiated constraints with respect to the candidate
/// derivatives, evaluated at a set of points: values[k][r][c] at point k (point 0: the start).
struct DummyCandidates {
  std::vector<std::vector<std::vector<double>>> values;  ///< [point][row][column]
  std::size_t forced = 0;      ///< the first `forced` columns must be taken (der(y))
  std::vector<bool> constant;  ///< per column: every entry is a constant expression
};

/// Chooses d columns, the forced ones among them, whose d x d block is regular at the start.
/// Several greedy orders are tried (constant columns first, the largest at the start first,
/// model order, its reverse); the chosen block is the one whose determinant varies least over
/// the points (min |det| / max |det|, 1 for a determinant that does not depend on the state),
/// since a block whose determinant can reach zero on the way makes the reduced DAE singular
/// there; between equally steady blocks, the one with the larger determinant (larger pivots).
/// Returns the columns in increasing order; empty when no block is regular at the start.
std::vector<std::size_t> chooseDummies(const DummyCandidates& candidates);

}  // namespace bondsim::dae::compiler
