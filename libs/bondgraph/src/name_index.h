// names already seen in one scope (parameters, ports, outputs, components), for the reader's
// duplicate checks: one hash probe per name instead of a comparison with every earlier one
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>

namespace bondsim::bondgraph::detail {

/// The first line each name was seen on in one scope.
class NameIndex {
 public:
  /// Records name at line; returns the line of an earlier one of the same name, if any.
  std::optional<int> add(std::string_view name, int line);

  /// Probes (add calls) made by every index in this process, all threads together [probes]:
  /// a work counter for the reader's scaling tests.
  static long long probes();

 private:
  std::unordered_map<std::string, int> lines_;
};

}  // namespace bondsim::bondgraph::detail
