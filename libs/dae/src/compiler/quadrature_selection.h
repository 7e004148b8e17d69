// which output-only integrators become quadratures: those whose rate reads no other quadrature
#pragma once

#include <bondsim/expr/expr.h>

#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace bondsim::dae::compiler {

/// Candidate quadratures: reduced unknown index -> (rate equation, rate expression).
using QuadratureCandidates = std::map<std::size_t, std::pair<std::size_t, expr::Expr>>;

/// Erases, in index order, each candidate whose rate reads a candidate still kept (by the
/// unknown's name in `names`, indexed like the map's keys), until every kept rate reads none.
/// One free-variable walk per rate: linear in the rates' size.
void dropQuadraturesReadingOthers(QuadratureCandidates& candidates,
                                  const std::vector<std::string>& names);

}  // namespace bondsim::dae::compiler
