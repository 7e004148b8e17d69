#pragma once

#include <array>
#include <map>
#include <string>

namespace bondsim::testing {

/// The probes of bondsim3d's --print-probes JSON: path -> world position (m). Throws
/// std::runtime_error on a coordinate that is not a whole number in C syntax.
std::map<std::string, std::array<double, 3>> parseProbesJson(const std::string& json);

}  // namespace bondsim::testing
