#include "run_metric.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "bondsim/expr/expr.h"
#include "bondsim/expr/parser.h"
#include "bondsim/expr/program.h"
#include "bondsim/expr/slot_map.h"

namespace bondsim::cli {

ResultTable readResultTable(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file + ": cannot read");
  ResultTable t;
  std::string line;
  std::getline(in, line);
  std::stringstream header(line);
  for (std::string cell; std::getline(header, cell, ',');) t.names.push_back(cell);
  for (int number = 2; std::getline(in, line); ++number) {
    std::vector<double> row;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) {
      double v = 0.0;
      const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), v);
      if (ec != std::errc() || end != cell.data() + cell.size()) {
        throw std::runtime_error(file + ":" + std::to_string(number) + ": '" + cell +
                                 "' is not a number");
      }
      row.push_back(v);
    }
    if (row.size() != t.names.size()) {
      throw std::runtime_error(file + ":" + std::to_string(number) + ": " +
                               std::to_string(row.size()) + " cells, the header has " +
                               std::to_string(t.names.size()));
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

struct RunMetric::Parsed {
  expr::Expr expression;
};

RunMetric::RunMetric(const std::string& text) : text_(text) {
  const size_t open = text.find('(');
  const std::string bad =
      "--metric expects AGG(EXPR) with AGG one of max, min, mean, final, "
      "initial, rms, integral, got '" +
      text + "'";
  if (open == std::string::npos || text.back() != ')') throw std::runtime_error(bad);
  aggregate_ = text.substr(0, open);
  if (aggregate_ != "max" && aggregate_ != "min" && aggregate_ != "mean" && aggregate_ != "final" &&
      aggregate_ != "initial" && aggregate_ != "rms" && aggregate_ != "integral") {
    throw std::runtime_error(bad);
  }
  try {
    parsed_ = std::make_unique<Parsed>(
        Parsed{expr::parse(text.substr(open + 1, text.size() - open - 2))});
  } catch (const expr::ParseError& e) {
    throw std::runtime_error("--metric '" + text + "': " + e.what());
  }
}

RunMetric::~RunMetric() = default;
RunMetric::RunMetric(RunMetric&&) noexcept = default;
RunMetric& RunMetric::operator=(RunMetric&&) noexcept = default;

double RunMetric::evaluate(const ResultTable& table) const {
  const expr::SlotMap slots(table.names);
  expr::Program program;
  try {
    program = expr::compile(parsed_->expression, slots);
  } catch (const expr::UnknownVariableError& e) {
    throw std::runtime_error("--metric '" + text_ + "': the results have no column '" + e.name() +
                             "'");
  }
  if (table.rows.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::vector<double> values;
  for (const auto& row : table.rows) values.push_back(program.evaluate(row));
  const auto time = [&](size_t k) { return table.rows[k].front(); };  // the first column
  double r = aggregate_ == "max" ? -INFINITY : aggregate_ == "min" ? INFINITY : 0.0;
  for (size_t k = 0; k < values.size(); ++k) {
    const double v = values[k];
    if (aggregate_ == "max") r = std::max(r, v);
    if (aggregate_ == "min") r = std::min(r, v);
    if (aggregate_ == "mean") r += v / static_cast<double>(values.size());
    if (aggregate_ == "rms") r += v * v / static_cast<double>(values.size());
    if (aggregate_ == "integral" && k > 0) r += 0.5 * (v + values[k - 1]) * (time(k) - time(k - 1));
  }
  if (aggregate_ == "final") return values.back();
  if (aggregate_ == "initial") return values.front();
  return aggregate_ == "rms" ? std::sqrt(r) : r;
}

}  // namespace bondsim::cli
