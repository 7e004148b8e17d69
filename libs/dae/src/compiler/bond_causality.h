#pragma once

// the causal strokes: which end of each power bond imposes its effort, from the flat system

#include <string>
#include <vector>

#include "bondsim/dae/compiled_model.h"
#include "flat_system.h"

namespace bondsim::dae::compiler {

/// What causality needs of the flat system as flattened, kept before elimination and index
/// reduction change it: per equation the unknowns it reads (index * 2, + 1 for a derivative x')
/// and its component, and per bond its effort unknown.
struct CausalStructure {
  std::vector<std::vector<std::size_t>> rows;  ///< per equation, encoded unknowns
  std::vector<std::string> components;         ///< per equation, its component path
  std::vector<bool> differential;              ///< per unknown, a state
  std::vector<std::string> names;              ///< per unknown, its name
  std::vector<long> bondEffort;                ///< per bond, its effort unknown (-1: none)
};

/// Records the structure of `sys` for assignCausality.
CausalStructure captureCausalStructure(const FlatSystem& sys);

/// The causality of every bond at both its ends and at the word-model ports it passes: the
/// element whose equation computes a bond's effort imposes it, in a maximum matching of the
/// equations to their unknowns in which every state is known and its derivative an unknown,
/// except the `derivativeStates` of index reduction, which are unknowns computed by their
/// element (derivative causality) while their derivatives are known.
std::vector<PortCausality> assignCausality(const CausalStructure& structure,
                                           const std::vector<FlatBond>& bonds,
                                           const std::vector<std::string>& derivativeStates,
                                           const std::vector<std::string>& derivativeComponents);

/// The algebraic loops of the same causal matching: the strongly connected blocks of two or more
/// unknowns of the graph in which each matched unknown depends on the other unknowns of its
/// equation, largest first (ties in the order of their first equation).
std::vector<AlgebraicLoop> findAlgebraicLoops(const CausalStructure& structure,
                                              const std::vector<std::string>& derivativeStates);

}  // namespace bondsim::dae::compiler
