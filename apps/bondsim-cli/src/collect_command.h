#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace bondsim::cli {

/// Everything `bondsim-cli collect` reads from its command line.
struct CollectOptions {
  std::string dir;                   ///< the sweep folder
  std::vector<std::string> metrics;  ///< --metric AGG(EXPR), repeatable
  std::string csv;                   ///< --out FILE.csv (default DIR/results.csv)
  std::string plot;                  ///< --plot FILE.png (default DIR/results.png)
  std::string plotSize = "900x600";  ///< --plot-size WxH
};

/// Parses the arguments after `collect`; returns an error text or nullopt.
std::optional<std::string> parseCollectOptions(const std::vector<std::string>& args,
                                               CollectOptions& out);

/// Computes every metric of every run in the sweep's manifest from runs/ID.csv into one
/// CSV (id, the swept parameters, the metrics; a missing run gives nan) and a PNG scatter
/// of the first metric over the first parameter, one series per value of the second.
/// Returns 0, or 1 when a run is missing or a file cannot be read or written.
int runCollect(const CollectOptions& options, std::ostream& out, std::ostream& err);

}  // namespace bondsim::cli
