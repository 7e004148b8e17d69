// substitution and free-variable walks, both memoised on node identity
#include "bondsim/expr/substitute.h"

#include <algorithm>
#include <atomic>
#include <unordered_map>
#include <unordered_set>

#include "node.h"

namespace bondsim::expr {
namespace {

using Lookup = std::function<std::optional<Expr>(const std::string&)>;

std::atomic<long long> walked{0};

Expr replace(const Expr& e, const Lookup& lookup, std::unordered_map<const Node*, Expr>& memo) {
  if (e.isConstant()) return e;
  if (e.isVariable()) {
    std::optional<Expr> r = lookup(e.name());
    return r ? *r : e;
  }
  if (auto it = memo.find(e.id()); it != memo.end()) return it->second;
  std::vector<Expr> args;
  args.reserve(e.args().size());
  bool changed = false;
  for (const Expr& a : e.args()) {
    args.push_back(replace(a, lookup, memo));
    changed = changed || args.back().id() != a.id();
  }
  Expr result = changed ? Expr::make(e.op(), std::move(args)) : e;
  memo.emplace(e.id(), result);
  return result;
}

void collect(const Expr& e, std::unordered_set<const Node*>& seen, std::vector<std::string>& out) {
  if (!seen.insert(e.id()).second) return;
  if (e.isVariable()) out.push_back(e.name());
  for (const Expr& a : e.args()) collect(a, seen, out);
}

}  // namespace

Expr substituteWith(const Expr& e, const Lookup& lookup) {
  checkDepth(e, "substitute");
  std::unordered_map<const Node*, Expr> memo;
  Expr result = replace(e, lookup, memo);
  walked.fetch_add(static_cast<long long>(memo.size()) + 1, std::memory_order_relaxed);
  return result;
}

Expr substitute(const Expr& e, const Substitution& replacements) {
  return substituteWith(e, [&](const std::string& name) -> std::optional<Expr> {
    auto it = replacements.find(name);
    if (it == replacements.end()) return std::nullopt;
    return it->second;
  });
}

Expr substitute(const Expr& e, std::string_view name, const Expr& replacement) {
  return substituteWith(e, [&](const std::string& v) -> std::optional<Expr> {
    if (v != name) return std::nullopt;
    return replacement;
  });
}

std::vector<std::string> freeVariables(const Expr& e) {
  checkDepth(e, "freeVariables");
  std::unordered_set<const Node*> seen;
  std::vector<std::string> names;
  collect(e, seen, names);
  walked.fetch_add(static_cast<long long>(seen.size()), std::memory_order_relaxed);
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return names;
}

bool dependsOn(const Expr& e, std::string_view name) {
  const std::vector<std::string> names = freeVariables(e);
  return std::binary_search(names.begin(), names.end(), name, std::less<>());
}

long long walkedNodes() {
  return walked.load(std::memory_order_relaxed);
}

}  // namespace bondsim::expr
