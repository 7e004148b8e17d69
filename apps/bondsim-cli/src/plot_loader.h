#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "bondsim/ui/plot_data.h"

namespace bondsim::cli {

/// Draws `plot` as a `width` x `height` PNG into `file` through the plot module, which is
/// loaded on the first call from $BONDSIM_CLI_PLOT_MODULE, else the first of
/// plotModuleCandidates(the running executable) that loads. Throws std::runtime_error naming
/// the file, or each module path tried and why it could not be loaded.
void savePlotImage(const ui::PlotData& plot, int width, int height, const std::string& file);

/// Where the plot module is looked for, in order: beside `executable` (the build tree), in
/// ../lib/<multiarch>/bondsim/ from its folder (an installed bin/), then the build tree's path.
std::vector<std::string> plotModuleCandidates(const std::filesystem::path& executable);

}  // namespace bondsim::cli
