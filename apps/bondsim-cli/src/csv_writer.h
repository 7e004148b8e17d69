#pragma once

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

namespace bondsim::cli {

/// Formats a double in the shortest text that reads back exactly, with '.' as
/// the decimal point whatever the locale ("nan", "inf" and "-inf" for the rest).
std::string formatCsvNumber(double value);

/// A finite number written in C syntax ("1.5", "-2e-3"), read the same in every locale;
/// nullopt for anything else (trailing text, inf, nan).
std::optional<double> parseFiniteNumber(const std::string& text);

/// Quotes a CSV header cell when it holds a comma, a quote or a line break.
std::string csvCell(const std::string& text);

/// Writes a results table row by row to a temporary file beside the target and
/// renames it into place on finish(), so a failed run never leaves half a file
/// under the final name (the partial table stays as `<name>.partial`). A symbolic
/// link is followed (its target is replaced); a directory, FIFO or device is refused.
class CsvWriter {
 public:
  /// Opens `<file>.partial` and writes the header; throws std::runtime_error naming the file
  /// (files::FileError if `file` is a directory, FIFO, socket or device).
  CsvWriter(std::filesystem::path file, const std::vector<std::string>& header);
  /// Appends one row (must have as many values as the header).
  void addRow(const std::vector<double>& values);
  /// Flushes, closes and renames into place; throws std::runtime_error on failure.
  void finish();
  /// Where the rows go until finish(): `<target>.partial`, beside the file a link leads to.
  const std::filesystem::path& partialPath() const { return partial_; }
  /// Rows written so far.
  std::size_t rows() const { return rows_; }

 private:
  std::filesystem::path file_;    // as the user gave it
  std::filesystem::path target_;  // the file renamed over: file_, or where its link leads
  std::filesystem::path partial_;
  std::ofstream out_;
  std::size_t columns_;
  std::size_t rows_ = 0;
};

}  // namespace bondsim::cli
