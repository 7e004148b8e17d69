// structural analysis: maximum matching of equations to unknowns, Dulmage-Mendelsohn blocks
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace bondsim::dae::compiler {

/// The incidence structure of a system: which unknowns each equation mentions.
struct Incidence {
  std::vector<std::vector<std::size_t>> rows;  ///< per equation, unknown indices (w or w')
  std::vector<std::string> equationNames;      ///< e.g. "J1: sum of flows"
  std::vector<std::string> unknownNames;       ///< e.g. "SE1.e"
};

/// Maximum bipartite matching (maximumMatching); result[i] is the unknown matched to
/// equation i, or -1.
std::vector<long> matchEquations(const Incidence& incidence);

/// nullopt-like empty string when the system is structurally regular, else a message naming
/// the over-determined equations and unknowns and the under-determined ones.
/// `culprit`, when given, receives the first over-determined equation (else the first
/// under-determined one, else the number of equations).
std::string structuralProblem(const Incidence& incidence, std::size_t* culprit = nullptr);

}  // namespace bondsim::dae::compiler
