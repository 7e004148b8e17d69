#pragma once

#include <algorithm>
#include <map>
#include <string>
#include <vector>

namespace bondsim::testing {

/// A numeric CSV table read back: its header names and column name -> values.
struct Table {
  std::vector<std::string> names;                      ///< the header, in order
  std::map<std::string, std::vector<double>> columns;  ///< values by column name
  /// The column named `n`; throws std::out_of_range when there is none.
  const std::vector<double>& operator[](const std::string& n) const { return columns.at(n); }
};

/// Reads a CSV file with a header line and numeric cells ("" and no rows when unreadable).
Table readCsvTable(const std::string& file);

/// Largest |table[column][i] - f(table["time"][i])| over the rows.
template <typename F>
double maxError(const Table& t, const std::string& column, F f) {
  double worst = 0.0;
  for (size_t i = 0; i < t["time"].size(); ++i) {
    const double e = t[column][i] - f(t["time"][i]);
    worst = std::max(worst, e < 0 ? -e : e);
  }
  return worst;
}

}  // namespace bondsim::testing
