#pragma once

#include <string>

namespace bondsim::dae::detail {

/// Shortest round-trip decimal text of a double, independent of the C/C++ locale; "nan" for
/// every NaN, "inf" and "-inf" for the infinities.
std::string formatNumber(double value);

}  // namespace bondsim::dae::detail
