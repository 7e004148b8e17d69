#include "test_files.h"

#include <fstream>
#include <sstream>

#include <unistd.h>

namespace bondsim::testing {

std::string readText(const std::string& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::vector<double>> readCsvRows(const std::string& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);  // the header
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::vector<double> values;
    for (std::string cell; std::getline(row, cell, ',');) values.push_back(std::stod(cell));
    rows.push_back(values);
  }
  return rows;
}

std::vector<std::vector<std::string>> readCsvCells(const std::string& file) {
  std::ifstream in(file);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::size_t start = 0;
    for (std::size_t comma; (comma = line.find(',', start)) != std::string::npos; start = comma + 1)
      cells.push_back(line.substr(start, comma - start));
    cells.push_back(line.substr(start));
    rows.push_back(cells);
  }
  return rows;
}

std::string scratchFile(const std::filesystem::path& binaryDir, const std::string& name) {
  const std::filesystem::path dir = binaryDir / "test-scratch";
  std::filesystem::create_directories(dir);
  const std::string file = (dir / name).string();
  std::filesystem::remove(file);
  std::filesystem::remove(file + ".partial");
  return file;
}

ScratchRoot::ScratchRoot(const std::string& name)
    : path(std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()))) {
  std::filesystem::remove_all(path);
  std::filesystem::create_directories(path / "Robots");
}

ScratchRoot::~ScratchRoot() {
  std::error_code ignored;
  std::filesystem::remove_all(path, ignored);
}

}  // namespace bondsim::testing
