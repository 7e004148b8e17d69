#include "number_format.h"

#include <array>
#include <charconv>
#include <cmath>

namespace bondsim::dae::detail {

std::string formatNumber(double value) {
  if (std::isnan(value)) return "nan";  // whatever its sign bit: sqrt(-1) gives -nan
  std::array<char, 64> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

}  // namespace bondsim::dae::detail
