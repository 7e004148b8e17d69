#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace bondsim::testing {

/// The whole text of a file ("" when it cannot be read).
std::string readText(const std::string& file);

/// The rows of a numeric CSV file after its header line, each as numbers.
std::vector<std::vector<double>> readCsvRows(const std::string& file);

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
