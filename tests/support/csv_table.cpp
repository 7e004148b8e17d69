#include "csv_table.h"

#include <fstream>
#include <sstream>

namespace bondsim::testing {

Table readCsvTable(const std::string& file) {
  std::ifstream in(file);
  Table t;
  std::string line;
  std::getline(in, line);
  std::stringstream header(line);
  for (std::string cell; std::getline(header, cell, ',');) t.names.push_back(cell);
  while (std::getline(in, line)) {
    std::stringstream row(line);
    size_t i = 0;
    for (std::string cell; std::getline(row, cell, ','); ++i) {
      t.columns[t.names.at(i)].push_back(std::stod(cell));
    }
  }
  return t;
}

}  // namespace bondsim::testing
