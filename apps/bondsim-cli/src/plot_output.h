#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "bondsim/dae/simulation.h"

namespace bondsim::cli {

/// Reads a plot size "WxH" in pixels; throws std::runtime_error quoting it.
std::pair<int, int> plotSize(const std::string& size);

/// Collects the display channels (or, for a model without displays, the named
/// outputs) against time and draws them into a PNG offscreen (through the plot module).
class PlotCollector {
 public:
  /// Series names, in OutputRow order.
  PlotCollector(std::vector<std::string> channels, std::vector<std::string> outputs);
  /// Adds one output row.
  void add(const dae::OutputRow& row);
  /// Draws an x-t plot of size "WxH" into `file` (PNG); throws std::runtime_error.
  void save(const std::string& file, const std::string& size, const std::string& title) const;
  /// Draws y against x for each "X:Y" pair of column names (channels or outputs), with equal
  /// scales on both axes, e.g. a path; throws std::runtime_error naming an unknown column.
  void saveXY(const std::string& file, const std::string& size, const std::string& title,
              const std::vector<std::string>& pairs) const;

 private:
  std::vector<std::string> channels_;
  std::vector<std::string> outputs_;
  std::vector<double> time_;                 // s
  std::vector<std::vector<double>> values_;  // [series][row]
  std::vector<std::vector<double>> all_;     // [channels then outputs][row]
};

}  // namespace bondsim::cli
