#pragma once

#include <optional>
#include <string>
#include <vector>

namespace bondsim::modeller {

/// A curve of named outputs for the "outputs x-y" plot: `y` over `x`.
struct OutputPair {
  std::string x;  ///< named output on the horizontal axis
  std::string y;  ///< named output on the vertical axis
  friend bool operator==(const OutputPair&, const OutputPair&) = default;
};

/// Reads "X:Y, X2:Y2" (the spelling of bondsim-cli --plot-xy; commas or spaces between pairs,
/// "" for none). On a bad entry returns nullopt and sets `error` to a message naming it.
std::optional<std::vector<OutputPair>> parseOutputPairs(const std::string& text,
                                                        std::string& error);

/// The text parseOutputPairs reads back, "X:Y, X2:Y2".
std::string outputPairsText(const std::vector<OutputPair>& pairs);

}  // namespace bondsim::modeller
