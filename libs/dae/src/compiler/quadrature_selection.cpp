#include "quadrature_selection.h"

#include <bondsim/expr/operators.h>
#include <bondsim/expr/simplify.h>
#include <bondsim/expr/substitute.h>

#include <algorithm>

#include <unordered_map>

namespace bondsim::dae::compiler {

std::optional<expr::Expr> explicitRate(const expr::Expr& row, const std::string& xdot) {
  const bool sum = row.op() == expr::Op::Add || row.op() == expr::Op::Sub;
  if (!sum || !row.arg(0).isVariable(xdot) || expr::dependsOn(row.arg(1), xdot)) {
    return std::nullopt;
  }
  return row.op() == expr::Op::Sub ? row.arg(1) : expr::simplify(-row.arg(1));
}

bool readsTimeAlone(const expr::Expr& rate) {
  const auto read = expr::freeVariables(rate);
  return std::all_of(read.begin(), read.end(), [](const std::string& v) { return v == "t"; });
}

void dropQuadraturesReadingOthers(QuadratureCandidates& candidates,
                                  const std::vector<std::string>& names) {
  std::unordered_map<std::string, std::size_t> candidateOf;
  for (const auto& [p, unused] : candidates) candidateOf.emplace(names.at(p), p);
  // per candidate, the candidates its rate reads (one walk each)
  std::map<std::size_t, std::vector<std::size_t>> reads;
  for (const auto& [p, rate] : candidates) {
    auto& list = reads[p];
    for (const auto& v : expr::freeVariables(rate.second)) {
      if (const auto it = candidateOf.find(v); it != candidateOf.end()) list.push_back(it->second);
    }
  }
  // a pass in index order; one that erases nothing ends it (a kept candidate read none that
  // was kept when it was looked at, and the set only shrinks)
  for (bool dropped = true; dropped;) {
    dropped = false;
    for (auto it = candidates.begin(); it != candidates.end();) {
      bool readsOne = false;
      for (const std::size_t q : reads[it->first]) readsOne = readsOne || candidates.count(q) != 0;
      if (readsOne) {
        it = candidates.erase(it);
        dropped = true;
      } else {
        ++it;
      }
    }
  }
}

}  // namespace bondsim::dae::compiler
