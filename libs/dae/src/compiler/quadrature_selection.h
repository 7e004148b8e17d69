// which integrators leave IDA: output-only ones whose rate reads no other quadrature, and those
// whose rate reads time alone
#pragma once

#include <bondsim/expr/expr.h>

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace bondsim::dae::compiler {

/// Candidate quadratures: reduced unknown index -> (rate equation, rate expression).
using QuadratureCandidates = std::map<std::size_t, std::pair<std::size_t, expr::Expr>>;

/// Erases, in index order, each candidate whose rate reads a candidate still kept (by the
/// unknown's name in `names`, indexed like the map's keys), until every kept rate reads none.
/// One free-variable walk per rate: linear in the rates' size.
/// The rate g of an integrator's row as built, x' - g (or x' + (-g) after simplification), where
/// `xdot` names x'; nullopt when the row has another form or g reads x'.
std::optional<expr::Expr> explicitRate(const expr::Expr& row, const std::string& xdot);

/// True if `rate` reads no variable but t (constants and parameters are folded in).
bool readsTimeAlone(const expr::Expr& rate);

void dropQuadraturesReadingOthers(QuadratureCandidates& candidates,
                                  const std::vector<std::string>& names);

}  // namespace bondsim::dae::compiler
