#pragma once

#include <memory>
#include <string>
#include <vector>

namespace bondsim::cli {

/// A numeric results table as `run --out` writes it: header names and rows.
struct ResultTable {
  std::vector<std::string> names;         ///< the header: time, channels, outputs
  std::vector<std::vector<double>> rows;  ///< one per output time, as long as names
};

/// Reads a results CSV (numbers with '.', any locale); throws std::runtime_error naming
/// the file and line of a bad row.
ResultTable readResultTable(const std::string& file);

/// A summary number of one run: AGG(EXPR), where EXPR is an expression over the table's
/// columns (docs/expressions.md) and AGG one of max, min, mean (over the rows), final,
/// initial, rms and integral (trapezoidal in time), e.g. max(abs(Xc-Xref)).
class RunMetric {
 public:
  /// Parses the metric; throws std::runtime_error with the reason.
  explicit RunMetric(const std::string& text);
  ~RunMetric();
  RunMetric(RunMetric&&) noexcept;
  RunMetric& operator=(RunMetric&&) noexcept;
  /// The text given, e.g. "max(abs(Xc-Xref))".
  const std::string& text() const { return text_; }
  /// The value over a table (nan for a table without rows); throws std::runtime_error
  /// naming a column the expression uses but the table lacks.
  double evaluate(const ResultTable& table) const;

 private:
  struct Parsed;
  std::string text_;
  std::string aggregate_;
  std::unique_ptr<Parsed> parsed_;
};

}  // namespace bondsim::cli
