#include "bondsim/files/line_index.h"

#include <algorithm>

namespace bondsim::files {

LineIndex::LineIndex(std::string_view text) {
  lineStarts_.push_back(0);
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n' || (text[i] == '\r' && (i + 1 == text.size() || text[i + 1] != '\n'))) {
      lineStarts_.push_back(i + 1);
    }
  }
}

int LineIndex::lineOf(std::ptrdiff_t offset) const {
  if (offset < 0) return 0;
  const auto it =
      std::upper_bound(lineStarts_.begin(), lineStarts_.end(), static_cast<std::size_t>(offset));
  return static_cast<int>(it - lineStarts_.begin());
}

std::optional<std::string> leadingBomProblem(std::string_view text) {
  constexpr std::string_view kBom = "\xEF\xBB\xBF";
  if (text.substr(0, 2 * kBom.size()) == std::string(kBom) + std::string(kBom)) {
    return "the text starts with two byte order marks";
  }
  return std::nullopt;
}

}  // namespace bondsim::files
