#include "index_reduction.h"

#include <bondsim/expr/derivative.h>
#include <bondsim/expr/operators.h>
#include <bondsim/expr/simplify.h>
#include <bondsim/expr/substitute.h>
#include <bondsim/expr/tree_eval.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <unordered_map>
#include <utility>

#include "compile_failure.h"
#include "dummy_selection.h"

namespace bondsim::dae::compiler {

using expr::Expr;

std::string dummyDerivativeName(const std::string& name) {
  return "der(" + name + ")";
}

namespace {

// one row of Pantelides' extended system: its incidence as (unknown, derivative level)
struct Row {
  std::vector<std::pair<std::size_t, int>> vars;
  long derivative = -1;  // the row made by differentiating this one
  int order = 0;         // times differentiated
  std::size_t original;  // the reduced equation it comes from
};

class Pantelides {
 public:
  Pantelides(std::vector<Row> rows, std::vector<int> highest)
      : rows_(std::move(rows)), highest_(std::move(highest)), assign_(highest_.size(), -1) {}

  /// Runs the algorithm; returns false (with the colored rows in `stuck`) where a second
  /// differentiation would be needed.
  bool run(std::vector<std::size_t>& stuck) {
    const std::size_t original = rows_.size();
    matched_.assign(original, false);
    // a cheap start: the rate rows take their states' derivatives, then each row a free unknown
    for (const bool rates : {true, false}) {
      for (std::size_t i = 0; i < original; ++i) {
        for (const auto& [p, level] : rows_[i].vars) {
          if (matched_[i] || level != highest_[p] || assign_[p] >= 0 || (rates && level != 1)) {
            continue;
          }
          assign_[p] = static_cast<long>(i);
          matched_[i] = true;
        }
      }
    }
    for (std::size_t k = 0; k < original; ++k) {
      std::size_t i = k;
      while (!matched_[i]) {
        ++epoch_;
        eqColor_.resize(rows_.size(), 0);
        varColor_.resize(highest_.size(), 0);
        if (augment(i)) {
          matched_[i] = true;
          break;
        }
        std::vector<std::size_t> eqs, vars;
        for (std::size_t e = 0; e < rows_.size(); ++e) {
          if (eqColor_[e] == epoch_) eqs.push_back(e);
        }
        for (std::size_t p = 0; p < highest_.size(); ++p) {
          if (varColor_[p] == epoch_) vars.push_back(p);
        }
        for (const std::size_t e : eqs) {
          if (rows_[e].order >= 1) {
            stuck = eqs;
            return false;
          }
        }
        for (const std::size_t p : vars) {
          if (highest_[p] >= 1) {
            stuck = eqs;
            return false;
          }
        }
        for (const std::size_t e : eqs) differentiate(e);
        for (const std::size_t p : vars) {
          ++highest_[p];
          const auto owner = static_cast<std::size_t>(assign_[p]);
          assign_[p] = rows_[owner].derivative;
          matched_[static_cast<std::size_t>(assign_[p])] = true;
        }
        i = static_cast<std::size_t>(rows_[i].derivative);
      }
    }
    return true;
  }

  const std::vector<Row>& rows() const { return rows_; }
  const std::vector<int>& highest() const { return highest_; }

 private:
  void differentiate(std::size_t e) {
    Row d;
    d.order = rows_[e].order + 1;
    d.original = rows_[e].original;
    std::set<std::pair<std::size_t, int>> vars;
    for (const auto& [p, level] : rows_[e].vars) {
      vars.emplace(p, level);
      vars.emplace(p, level + 1);
    }
    d.vars.assign(vars.begin(), vars.end());
    rows_[e].derivative = static_cast<long>(rows_.size());
    rows_.push_back(std::move(d));
    eqColor_.push_back(0);
    matched_.push_back(false);
  }

  // an augmenting path from row i over the highest derivatives, depth first without recursion
  bool augment(std::size_t start) {
    struct Frame {
      std::size_t row;
      std::size_t next = 0;  // position in the row's vars
      long via = -1;         // the variable that led here
    };
    std::vector<Frame> stack{{start}};
    eqColor_[start] = epoch_;
    // a free highest variable of any row on the path ends it
    const auto freeVariable = [&](std::size_t row) -> long {
      for (const auto& [p, level] : rows_[row].vars) {
        if (level == highest_[p] && assign_[p] < 0) return static_cast<long>(p);
      }
      return -1;
    };
    if (const long p = freeVariable(start); p >= 0) {
      assign_[static_cast<std::size_t>(p)] = static_cast<long>(start);
      return true;
    }
    while (!stack.empty()) {
      Frame& f = stack.back();
      const auto& vars = rows_[f.row].vars;
      bool descended = false;
      while (f.next < vars.size()) {
        const auto [p, level] = vars[f.next++];
        if (level != highest_[p] || varColor_[p] == epoch_) continue;
        varColor_[p] = epoch_;
        const auto owner = static_cast<std::size_t>(assign_[p]);
        if (eqColor_[owner] == epoch_) continue;
        eqColor_[owner] = epoch_;
        if (const long q = freeVariable(owner); q >= 0) {
          // flip the path: owner takes q, each row on the stack takes the variable below it
          assign_[static_cast<std::size_t>(q)] = static_cast<long>(owner);
          long var = static_cast<long>(p);
          for (auto it = stack.rbegin(); it != stack.rend(); ++it) {
            assign_[static_cast<std::size_t>(var)] = static_cast<long>(it->row);
            var = it->via;
          }
          return true;
        }
        stack.push_back({owner, 0, static_cast<long>(p)});
        descended = true;
        break;
      }
      if (!descended) stack.pop_back();
    }
    return false;
  }

  std::vector<Row> rows_;
  std::vector<int> highest_;
  std::vector<long> assign_;  // per unknown, the row matched to its highest derivative
  std::vector<bool> matched_;
  std::vector<long> eqColor_, varColor_;
  long epoch_ = 0;
};

std::string rowName(const FlatSystem& sys, const ReducedSystem& reduced, std::size_t i) {
  const auto& eq = sys.equations[reduced.equations[i]];
  return eq.component + ": " + eq.what;
}

// d/dt of a row whose derivatives are x' (states) and der(y) (algebraic unknowns)
Expr timeDerivative(const Expr& row, const std::vector<std::string>& names, std::size_t states,
                    const std::unordered_map<std::string, std::size_t>& index) {
  Expr sum = expr::differentiate(row, "t");
  for (const auto& v : expr::freeVariables(row)) {
    const auto it = index.find(v);
    if (it == index.end()) continue;  // t, held modes, ipc inputs: constant between events
    const std::size_t p = it->second;
    const Expr rate =
        Expr::variable(p < states ? derivativeName(names[p]) : dummyDerivativeName(names[p]));
    sum = sum + expr::differentiate(row, v) * rate;
  }
  return expr::simplify(sum);
}

double valueAt(const Expr& e, const std::map<std::string, double>& start) {
  expr::SlotMap slots;
  std::vector<double> values;
  for (const auto& v : expr::freeVariables(e)) {
    slots.add(v);
    const auto it = start.find(v);
    values.push_back(it == start.end() ? 0.0 : it->second);
  }
  return expr::evaluateTree(e, slots, values);
}

}  // namespace

IndexReduction reduceIndex(FlatSystem& sys, ReducedSystem& reduced, std::vector<Expr>& lowered,
                           std::vector<std::string>& names, std::size_t& states,
                           const std::function<Expr(const Expr&)>& direct, bool enabled) {
  IndexReduction report;
  const std::size_t n = names.size();
  if (!enabled) {
    report.index = 0;  // not analysed
    return report;
  }
  if (lowered.size() != n || n == 0) return report;
  std::unordered_map<std::string, std::size_t> unknownOf, derivativeOf;
  for (std::size_t p = 0; p < n; ++p) {
    unknownOf.emplace(names[p], p);
    if (p < states) derivativeOf.emplace(derivativeName(names[p]), p);
  }
  std::vector<Row> rows(n);
  for (std::size_t i = 0; i < n; ++i) {
    rows[i].original = i;
    for (const auto& v : expr::freeVariables(lowered[i])) {
      if (auto it = unknownOf.find(v); it != unknownOf.end())
        rows[i].vars.emplace_back(it->second, 0);
      if (auto it = derivativeOf.find(v); it != derivativeOf.end()) {
        rows[i].vars.emplace_back(it->second, 1);
      }
    }
  }
  std::vector<int> highest(n, 0);
  for (std::size_t p = 0; p < states; ++p) highest[p] = 1;
  Pantelides pantelides(std::move(rows), std::move(highest));
  std::vector<std::size_t> stuck;
  if (!pantelides.run(stuck)) {
    std::string list;
    for (const std::size_t e : stuck) {
      const std::size_t i = pantelides.rows()[e].original;
      if (list.find(rowName(sys, reduced, i)) != std::string::npos) continue;
      list += (list.empty() ? "" : ", ") + rowName(sys, reduced, i);
    }
    const auto& origin =
        sys.equations[reduced.equations[pantelides.rows()[stuck.front()].original]];
    fail(origin.origin,
         "the structural index is above 2 (storage elements in derivative "
         "causality whose constraints need a second differentiation): " +
             list + "; only index 2 is reduced");
  }
  // the differentiated rows and the algebraic unknowns that appear differentiated
  std::vector<std::size_t> differentiated;  // reduced equations
  for (const Row& r : pantelides.rows()) {
    if (r.order == 1) differentiated.push_back(r.original);
  }
  if (differentiated.empty()) return report;
  report.index = 2;
  std::vector<Expr> derivatives;
  for (const std::size_t i : differentiated) {
    for (const auto& v : expr::freeVariables(lowered[i])) {
      if (isLiveSlot(v)) {
        const auto& origin = sys.equations[reduced.equations[i]];
        fail(origin.origin,
             "parameter '" + v.substr(4) +
                 "' cannot be live: index reduction differentiates the constraint '" +
                 rowName(sys, reduced, i) +
                 "' that reads it, and a change would make the states jump");
      }
      if (derivativeOf.count(v)) {
        const auto& origin = sys.equations[reduced.equations[i]];
        fail(origin.origin, "the constraint '" + rowName(sys, reduced, i) +
                                "' reads a derivative: the structural index is above 2");
      }
    }
    derivatives.push_back(timeDerivative(lowered[i], names, states, unknownOf));
    report.differentiated.push_back(rowName(sys, reduced, i));
  }
  std::vector<std::size_t> algebraicDerived;  // y with der(y)
  for (std::size_t p = states; p < n; ++p) {
    if (pantelides.highest()[p] == 1) algebraicDerived.push_back(p);
  }
  // dummy derivatives: every der(y), then states by pivoting on d(derivative rows)/d(x')
  std::map<std::string, double> start;
  for (std::size_t p = 0; p < n; ++p) start[names[p]] = sys.unknowns[reduced.unknowns[p]].initial;
  start["t"] = 0.0;
  const std::size_t d = derivatives.size();
  std::vector<std::string> columns;
  for (const std::size_t p : algebraicDerived) columns.push_back(dummyDerivativeName(names[p]));
  std::set<std::size_t> candidateStates;
  for (const Expr& r : derivatives) {
    for (const auto& v : expr::freeVariables(r)) {
      if (auto it = derivativeOf.find(v); it != derivativeOf.end())
        candidateStates.insert(it->second);
    }
  }
  for (const std::size_t p : candidateStates) columns.push_back(derivativeName(names[p]));
  // the partial derivatives, at the start and at a few generic points (a block that is regular
  // at the start may turn singular on the way: its determinant then varies between the points)
  DummyCandidates choice;
  choice.forced = algebraicDerived.size();
  choice.constant.assign(columns.size(), true);
  std::vector<std::vector<Expr>> partials(d, std::vector<Expr>(columns.size()));
  std::set<std::string> read;
  for (std::size_t r = 0; r < d; ++r) {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      partials[r][c] = direct(expr::simplify(expr::differentiate(derivatives[r], columns[c])));
      choice.constant[c] = choice.constant[c] && partials[r][c].isConstant();
      for (auto& v : expr::freeVariables(partials[r][c])) read.insert(std::move(v));
    }
  }
  std::vector<std::map<std::string, double>> points{start};
  std::mt19937 generator(20261217);
  std::uniform_real_distribution<double> generic(-2.0, 2.0);
  for (int k = 0; k < 4; ++k) {
    std::map<std::string, double> point;
    for (const auto& v : read) point[v] = generic(generator);
    points.push_back(std::move(point));
  }
  for (const auto& point : points) {
    std::vector<std::vector<double>> values(d, std::vector<double>(columns.size()));
    bool finite = true;
    for (std::size_t r = 0; r < d; ++r) {
      for (std::size_t c = 0; c < columns.size(); ++c) {
        values[r][c] = valueAt(partials[r][c], point);
        finite = finite && std::isfinite(values[r][c]);
      }
    }
    if (finite || choice.values.empty()) choice.values.push_back(std::move(values));
  }
  const std::vector<std::size_t> chosen = chooseDummies(choice);
  if (chosen.empty()) {
    const auto& origin = sys.equations[reduced.equations[differentiated.front()]];
    std::string list;
    for (const auto& s : report.differentiated) list += (list.empty() ? "" : ", ") + s;
    fail(origin.origin,
         "index reduction found no regular choice of states for the differentiated constraints " +
             list + " at the start values");
  }
  std::vector<std::size_t> dummies;  // states
  const std::vector<std::size_t> candidates(candidateStates.begin(), candidateStates.end());
  for (const std::size_t c : chosen) {
    if (c >= choice.forced) dummies.push_back(candidates[c - choice.forced]);
  }
  std::sort(dummies.begin(), dummies.end());
  // rewrite: x' of each dummy state becomes der(x) in its rate row and the derivative rows
  expr::Substitution toDummy;
  for (const std::size_t p : dummies) {
    toDummy.emplace(derivativeName(names[p]), Expr::variable(dummyDerivativeName(names[p])));
    report.dummyStates.push_back(names[p]);
    report.dummyComponents.push_back(sys.unknowns[reduced.unknowns[p]].component);
  }
  const auto rewrite = [&](const Expr& e) { return expr::simplify(expr::substitute(e, toDummy)); };
  std::vector<bool> isDummy(n, false);
  for (const std::size_t p : dummies) isDummy[p] = true;
  // the state each rate row belongs to
  std::vector<long> stateOfRow(n, -1);
  for (std::size_t i = 0; i < states; ++i) {
    for (const auto& v : expr::freeVariables(lowered[i])) {
      if (auto it = derivativeOf.find(v); it != derivativeOf.end()) {
        stateOfRow[i] = static_cast<long>(it->second);
      }
    }
  }
  // new order: kept states, algebraic unknowns, dummy states, der() unknowns; rows alike
  std::vector<std::size_t> unknowns;
  std::vector<std::string> newNames;
  for (std::size_t p = 0; p < n; ++p) {
    if (p < states && !isDummy[p]) {
      unknowns.push_back(reduced.unknowns[p]);
      newNames.push_back(names[p]);
    }
  }
  const std::size_t kept = unknowns.size();
  for (std::size_t p = states; p < n; ++p) {
    unknowns.push_back(reduced.unknowns[p]);
    newNames.push_back(names[p]);
  }
  const auto addUnknown = [&](std::size_t p) {
    const auto& u = sys.unknowns[reduced.unknowns[p]];
    const std::string name = dummyDerivativeName(u.name);
    sys.unknowns.push_back({name, u.component, false, 0.0});
    sys.unknownIndex.emplace(name, sys.unknowns.size() - 1);
    unknowns.push_back(sys.unknowns.size() - 1);
    newNames.push_back(name);
  };
  for (const std::size_t p : dummies) {
    sys.unknowns[reduced.unknowns[p]].differential = false;
    unknowns.push_back(reduced.unknowns[p]);
    newNames.push_back(names[p]);
  }
  for (const std::size_t p : dummies) addUnknown(p);
  for (const std::size_t p : algebraicDerived) addUnknown(p);
  std::vector<std::size_t> equations;
  std::vector<Expr> rowsOut;
  for (std::size_t i = 0; i < states; ++i) {
    if (stateOfRow[i] >= 0 && isDummy[static_cast<std::size_t>(stateOfRow[i])]) continue;
    equations.push_back(reduced.equations[i]);
    rowsOut.push_back(lowered[i]);
  }
  for (std::size_t i = states; i < n; ++i) {
    equations.push_back(reduced.equations[i]);
    rowsOut.push_back(lowered[i]);
  }
  for (std::size_t i = 0; i < states; ++i) {
    if (stateOfRow[i] < 0 || !isDummy[static_cast<std::size_t>(stateOfRow[i])]) continue;
    equations.push_back(reduced.equations[i]);
    rowsOut.push_back(rewrite(lowered[i]));
  }
  for (std::size_t k = 0; k < differentiated.size(); ++k) {
    const auto& eq = sys.equations[reduced.equations[differentiated[k]]];
    FlatEquation copy{rewrite(derivatives[k]), eq.component, "d/dt of " + eq.what, false,
                      eq.origin};
    sys.equations.push_back(std::move(copy));
    equations.push_back(sys.equations.size() - 1);
    rowsOut.push_back(sys.equations.back().residual);
  }
  reduced.unknowns = std::move(unknowns);
  reduced.equations = std::move(equations);
  reduced.residuals = rowsOut;
  lowered = std::move(rowsOut);
  names = std::move(newNames);
  states = kept;
  return report;
}

}  // namespace bondsim::dae::compiler
