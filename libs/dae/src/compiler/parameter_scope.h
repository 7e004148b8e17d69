// lexical parameter scopes: own parameters, then enclosing documents, outer overrides winning
#pragma once

#include <bondsim/bondgraph/model.h>
#include <bondsim/expr/expr.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "bondsim/dae/compiled_model.h"
#include "compile_failure.h"

namespace bondsim::dae::compiler {

/// The parameters visible at one level (a document or a component), with a parent scope.
class ParameterScope {
 public:
  /// A scope named `path` ("" for the top document) inside `parent` (may be null).
  ParameterScope(const ParameterScope* parent, std::string path, Origin origin);
  /// Declares a parameter whose text is evaluated in `evaluatedIn` (null: this scope).
  void define(const bondgraph::Parameter& parameter, const ParameterScope* evaluatedIn,
              const Origin& origin);
  /// True if this scope itself declares `name`.
  bool declares(const std::string& name) const;
  /// Replaces the value of a declared parameter by a fixed number (`--set`).
  void fix(const std::string& name, double value);
  /// Makes a declared parameter live: expressions read it as the variable `slot` (a runtime
  /// slot, CompileOptions::liveParameters), and so does every parameter computed from it.
  void makeLive(const std::string& name, const std::string& slot);
  /// The value of `name` as an expression: a constant, or over the live slots it depends on;
  /// nullopt when nobody declares it.
  std::optional<expr::Expr> lookupExpression(const std::string& name) const;
  /// The value of `name` here or in an enclosing scope; nullopt when nobody declares it.
  std::optional<double> lookup(const std::string& name) const;
  /// Every parameter of this scope, evaluated, appended to `out` with hierarchical names.
  void collect(std::vector<ParameterValue>& out) const;
  /// Names declared here, in declaration order.
  const std::vector<std::string>& names() const { return order_; }
  /// The scope's path ("" for the top document).
  const std::string& path() const { return path_; }

 private:
  struct Entry {
    std::string text;
    std::string units;
    const ParameterScope* evaluatedIn = nullptr;
    Origin origin;
    std::optional<double> value;
    std::optional<expr::Expr> expression;  // over live slots; set once computed
    std::string liveSlot;                  // non-empty: a live parameter
    bool evaluating = false;
  };
  double evaluate(const std::string& name, Entry& entry) const;
  expr::Expr expression(const std::string& name, Entry& entry) const;

  const ParameterScope* parent_;
  std::string path_;
  Origin origin_;
  std::vector<std::string> order_;
  mutable std::map<std::string, Entry> entries_;
};

/// Parses `text` of property `property`, resolving names through `local` first (inputs,
/// locals, t), then `scope`'s parameters (folded to constants, live ones as their slots);
/// simplified. Errors name the
/// component, the property and the name, or the parse column.
expr::Expr resolveExpression(const std::string& text, const std::string& property,
                             const std::map<std::string, expr::Expr>& local,
                             const ParameterScope& scope, const Origin& origin);

}  // namespace bondsim::dae::compiler
