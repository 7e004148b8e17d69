// substitution of variables and the list of free variables
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bondsim/expr/expr.h"

namespace bondsim::expr {

/// Maps variable names to replacement expressions.
using Substitution = std::map<std::string, Expr, std::less<>>;

/// e with every variable named in replacements replaced by its expression (replacements are
/// not substituted again). Untouched subtrees stay shared; the result is not simplified, so call
/// simplify() to fold e.g. parameter values.
Expr substitute(const Expr& e, const Substitution& replacements);

/// e with the variable name replaced by replacement.
Expr substitute(const Expr& e, std::string_view name, const Expr& replacement);

/// e with each variable v replaced by lookup(v) where that returns a value.
Expr substituteWith(const Expr& e,
                    const std::function<std::optional<Expr>(const std::string&)>& lookup);

/// Names of the variables in e (t included, pi excluded), sorted, each once.
std::vector<std::string> freeVariables(const Expr& e);

/// True if the variable name occurs in e.
bool dependsOn(const Expr& e, std::string_view name);

/// Distinct nodes that freeVariables, dependsOn and the substitutions have visited in this
/// process, all threads together [nodes]: a work counter for the compiler's scaling tests.
long long walkedNodes();

}  // namespace bondsim::expr
