#include "structural_analysis.h"

#include <deque>
#include <set>

#include "bipartite_matching.h"

namespace bondsim::dae::compiler {

namespace {

std::string list(const std::vector<std::string>& names) {
  std::string out;
  const std::size_t shown = std::min<std::size_t>(names.size(), 12);
  for (std::size_t i = 0; i < shown; ++i) out += (i ? ", " : "") + names[i];
  if (names.size() > shown) out += ", ... (" + std::to_string(names.size() - shown) + " more)";
  return out;
}

}  // namespace

std::vector<long> matchEquations(const Incidence& inc) {
  return maximumMatching(inc.rows, inc.unknownNames.size());
}

std::string structuralProblem(const Incidence& inc, std::size_t* culprit) {
  const std::vector<long> eqToVar = matchEquations(inc);
  const std::size_t ne = inc.rows.size();
  const std::size_t nv = inc.unknownNames.size();
  std::vector<long> varToEq(nv, -1);
  std::vector<std::vector<std::size_t>> cols(nv);
  for (std::size_t e = 0; e < ne; ++e) {
    if (eqToVar[e] >= 0) varToEq[eqToVar[e]] = static_cast<long>(e);
    for (std::size_t v : inc.rows[e]) cols[v].push_back(e);
  }
  // over-determined: reachable from unmatched equations by alternating paths
  std::set<std::size_t> overEq, overVar, underEq, underVar;
  std::deque<std::size_t> queue;
  for (std::size_t e = 0; e < ne; ++e) {
    if (eqToVar[e] < 0 && overEq.insert(e).second) queue.push_back(e);
  }
  while (!queue.empty()) {
    const std::size_t e = queue.front();
    queue.pop_front();
    for (std::size_t v : inc.rows[e]) {
      if (!overVar.insert(v).second) continue;
      const long m = varToEq[v];
      if (m >= 0 && overEq.insert(m).second) queue.push_back(m);
    }
  }
  // under-determined: reachable from unmatched unknowns
  for (std::size_t v = 0; v < nv; ++v) {
    if (varToEq[v] < 0 && underVar.insert(v).second) queue.push_back(v);
  }
  while (!queue.empty()) {
    const std::size_t v = queue.front();
    queue.pop_front();
    for (std::size_t e : cols[v]) {
      if (!underEq.insert(e).second) continue;
      const long m = eqToVar[e];
      if (m >= 0 && underVar.insert(m).second) queue.push_back(m);
    }
  }
  if (culprit != nullptr) {
    *culprit = !overEq.empty() ? *overEq.begin() : !underEq.empty() ? *underEq.begin() : ne;
  }
  if (overEq.empty() && underVar.empty()) return {};
  const auto names = [](const std::set<std::size_t>& ids, const std::vector<std::string>& all) {
    std::vector<std::string> out;
    for (std::size_t i : ids) out.push_back(all[i]);
    return out;
  };
  std::string message = "structurally singular model";
  if (ne != nv) {
    message += " (" + std::to_string(ne) + " equations for " + std::to_string(nv) + " unknowns)";
  }
  if (!overEq.empty()) {
    message += "; over-determined: the equations " + list(names(overEq, inc.equationNames)) +
               (overVar.empty() ? " involve no unknown"
                                : " all constrain only " + list(names(overVar, inc.unknownNames)));
  }
  if (!underVar.empty()) {
    message += "; under-determined: " + list(names(underVar, inc.unknownNames)) +
               (underEq.empty() ? " appear in no equation"
                                : " are fixed only by " + list(names(underEq, inc.equationNames)));
  }
  return message;
}

}  // namespace bondsim::dae::compiler
