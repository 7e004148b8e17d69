#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace bondsim::testing {

/// The whole text of a file ("" when it cannot be read).
std::string readText(const std::string& file);

/// The rows of a numeric CSV file after its header line, each as numbers.
std::vector<std::vector<double>> readCsvRows(const std::string& file);

/// Every line of a CSV file, the header included, as its text cells (empty cells kept), so that
/// a test can check how numbers are written.
std::vector<std::vector<std::string>> readCsvCells(const std::string& file);

/// The path `<binaryDir>/test-scratch/<name>` for a test's output, its folder created and an old
/// file of that name and its `.partial` removed.
std::string scratchFile(const std::filesystem::path& binaryDir, const std::string& name);

/// A fresh model root `<temp>/<name>_<pid>` with an empty Robots/ folder, removed with all it
/// holds when the object goes.
struct ScratchRoot {
  /// creates the folder (removing an old one of that name first)
  explicit ScratchRoot(const std::string& name);
  ~ScratchRoot();
  ScratchRoot(const ScratchRoot&) = delete;
  ScratchRoot& operator=(const ScratchRoot&) = delete;
  std::filesystem::path path;  ///< the model root
};

}  // namespace bondsim::testing
