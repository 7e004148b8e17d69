// maximum matching of equations to unknowns (Hopcroft-Karp), the first step of structural analysis
#pragma once

#include <cstddef>
#include <vector>

namespace bondsim::dae::compiler {

/// Maximum bipartite matching of equations to unknowns by Hopcroft-Karp after a greedy start,
/// O(E sqrt(V)) in the worst case and about O(E) on bond graphs. `rows[i]` lists the unknown
/// indices (< `unknowns`) that equation i mentions; result[i] is the unknown matched to
/// equation i, or -1.
std::vector<long> maximumMatching(const std::vector<std::vector<std::size_t>>& rows,
                                  std::size_t unknowns);

/// Incidence entries read by every maximumMatching call so far, in every thread (the work count
/// that the complexity tests and `info --timings` compare across model sizes).
long long matchingVisits();

}  // namespace bondsim::dae::compiler
