#include "compile_steps.h"

#include <bondsim/expr/derivative.h>
#include <bondsim/expr/jacobian.h>
#include <bondsim/expr/operators.h>
#include <bondsim/expr/parser.h>
#include <bondsim/expr/program.h>
#include <bondsim/expr/simplify.h>

#include <map>

#include "compile_failure.h"
#include "trivial_elimination.h"

namespace bondsim::dae::compiler {

using expr::Expr;

// the named outputs, resolved over the hierarchical names
std::vector<Expr> resolveOutputs(const bondgraph::Model& model, const FlatSystem& sys) {
  std::vector<Expr> out;
  for (const auto& o : model.outputs) {
    const Origin origin{model.sourceFile, o.line, ""};
    Expr parsed;
    try {
      parsed = expr::parse(o.expression);
    } catch (const expr::ParseError& e) {
      fail(origin,
           "output '" + o.name + "': column " + std::to_string(e.column()) + ": " + e.reason());
    }
    out.push_back(expr::simplify(expr::substituteWith(parsed, [&](const std::string& v) {
      if (v == "t") return std::optional<Expr>(Expr::variable("t"));
      auto it = sys.names.find(v);
      if (it != sys.names.end()) return std::optional<Expr>(it->second);
      for (const auto& live : sys.liveParameters) {
        if (live == v) return std::optional<Expr>(Expr::variable(liveSlotName(v)));
      }
      for (const auto& p : sys.parameters) {
        if (p.name == v) return std::optional<Expr>(Expr::constant(p.value));
      }
      fail(origin, "output '" + o.name + "': unknown name '" + v + "'");
    })));
  }
  return out;
}

// incidence of residuals on unknowns (a derivative x' counts for x)
Incidence incidence(const std::vector<Expr>& residuals, std::vector<std::string> eqNames,
                    const std::vector<std::string>& unknowns) {
  std::map<std::string, std::size_t> index;
  for (std::size_t j = 0; j < unknowns.size(); ++j) {
    index.emplace(unknowns[j], j);
    index.emplace(derivativeName(unknowns[j]), j);
  }
  Incidence inc;
  for (const Expr& r : residuals) {
    std::vector<std::size_t> row;
    for (const auto& v : expr::freeVariables(r)) {
      auto it = index.find(v);
      if (it != index.end()) row.push_back(it->second);
    }
    inc.rows.push_back(std::move(row));
  }
  inc.equationNames = std::move(eqNames);
  inc.unknownNames = unknowns;
  return inc;
}

void checkStructure(const Incidence& inc, const bondgraph::Model& model,
                    const std::vector<Origin>& origins) {
  std::size_t culprit = 0;
  const std::string problem = structuralProblem(inc, &culprit);
  if (problem.empty()) return;
  if (culprit < origins.size() && origins[culprit].line > 0) fail(origins[culprit], problem);
  fail({model.sourceFile, 0, ""}, problem);
}

// the Jacobian dF/dw + cj dF/dw' in CSC order
void compileJacobian(CompiledData& d, const std::vector<Expr>& residuals,
                     const expr::SlotMap& slots) {
  std::vector<std::string> columns = d.unknownNames;
  for (std::size_t s = 0; s < d.states; ++s) columns.push_back(derivativeName(d.unknownNames[s]));
  const auto entries = expr::sparseJacobian(residuals, columns);
  std::map<std::pair<std::size_t, std::size_t>, Expr> byColumn;
  const Expr cj = Expr::variable("cj");
  for (const auto& e : entries) {
    const bool rate = e.column >= d.n;
    const std::size_t col = rate ? e.column - d.n : e.column;
    Expr& slot = byColumn[{col, e.row}];
    slot = slot + (rate ? cj * e.derivative : e.derivative);
  }
  std::vector<std::pair<std::size_t, std::size_t>> cells;
  std::vector<Expr> values;
  for (const auto& [key, value] : byColumn) {
    cells.emplace_back(key.second, key.first);
    values.push_back(value);
  }
  d.pattern = SparsePattern::fromEntries(d.n, d.n, cells);
  d.jacobian = expr::compile(values, slots);
}

// ddt:u -> du/dt = du/dt|explicit + sum du/dx x' with u solved for time and states
expr::Substitution resolveDerivatives(const FlatSystem& sys, const bondgraph::Model& model) {
  expr::Substitution out;
  if (sys.derivatives.empty()) return out;
  const ReducedSystem explicitForms = eliminateTrivialEquations(sys, true);
  for (const auto& der : sys.derivatives) {
    Expr u = Expr::variable(der.input);
    if (auto it = explicitForms.eliminated.find(der.input); it != explicitForms.eliminated.end()) {
      u = it->second;
    }
    u = expr::simplify(expr::substitute(u, out));  // earlier differentiators feeding this one
    Expr rate = expr::differentiate(u, "t");
    for (const auto& v : expr::freeVariables(u)) {
      auto index = sys.unknownIndex.find(v);
      if (index == sys.unknownIndex.end()) continue;
      if (!sys.unknowns[index->second].differential) {
        fail({model.sourceFile, 0, der.component}, "cannot differentiate input '" + der.input +
                                                       "': it depends on the algebraic '" + v +
                                                       "'");
      }
      rate = rate + expr::differentiate(u, v) * Expr::variable(derivativeName(v));
    }
    out.emplace(der.placeholder, expr::simplify(rate));
  }
  return out;
}

}  // namespace bondsim::dae::compiler
