#include "csv_writer.h"

#include <charconv>
#include <cmath>
#include <stdexcept>

#include "bondsim/files/output_path.h"

namespace bondsim::cli {

std::string formatCsvNumber(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  if (ec != std::errc()) return "nan";
  return std::string(buffer, end);
}

std::optional<double> parseFiniteNumber(const std::string& text) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v)) {
    return std::nullopt;
  }
  return v;
}

std::string csvCell(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

CsvWriter::CsvWriter(std::filesystem::path file, const std::vector<std::string>& header)
    : file_(std::move(file)), target_(files::resolveOutputPath(file_)), columns_(header.size()) {
  partial_ = target_;
  partial_ += ".partial";
  std::error_code ignored;
  std::filesystem::remove(partial_, ignored);  // a link left there must not be written through
  out_.open(partial_, std::ios::binary | std::ios::trunc);
  if (!out_) {
    throw std::runtime_error(file_.string() + ": cannot open '" + partial_.string() +
                             "' for writing");
  }
  for (size_t i = 0; i < header.size(); ++i) out_ << (i ? "," : "") << csvCell(header[i]);
  out_ << '\n';
}

void CsvWriter::addRow(const std::vector<double>& values) {
  if (values.size() != columns_) {
    throw std::logic_error("CsvWriter: row has " + std::to_string(values.size()) +
                           " values, header has " + std::to_string(columns_));
  }
  std::string line;
  for (size_t i = 0; i < values.size(); ++i) {
    if (i) line += ',';
    line += formatCsvNumber(values[i]);
  }
  line += '\n';
  out_ << line;
  ++rows_;
}

void CsvWriter::finish() {
  out_.flush();
  out_.close();
  if (!out_)
    throw std::runtime_error(file_.string() + ": writing '" + partial_.string() + "' failed");
  std::error_code ec;
  std::filesystem::rename(partial_, target_, ec);
  if (ec)
    throw std::runtime_error(file_.string() + ": cannot move results into place: " + ec.message());
}

}  // namespace bondsim::cli
