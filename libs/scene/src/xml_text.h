// helpers of the XML readers: line numbers of byte offsets, line ends, error snippets
#pragma once

#include <algorithm>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace bondsim::scene::detail {

/// maps byte offsets of one text to 1-based line numbers
class LineIndex {
 public:
  /// indexes the newlines of `text` (which must stay unchanged while offsets are looked up)
  explicit LineIndex(std::string_view text) {
    for (std::size_t i = 0; i < text.size(); ++i) {
      if (text[i] == '\n') newlines_.push_back(i);
    }
  }
  /// the 1-based line of byte `offset`; 0 for a negative offset
  int lineOf(std::ptrdiff_t offset) const {
    if (offset < 0) return 0;
    auto it =
        std::lower_bound(newlines_.begin(), newlines_.end(), static_cast<std::size_t>(offset));
    return static_cast<int>(it - newlines_.begin()) + 1;
  }

 private:
  std::vector<std::size_t> newlines_;
};

/// `xml` with CRLF turned into LF, so that a parser's byte offsets match the counted lines
std::string normaliseLineEnds(std::string_view xml);

/// " near '<text>'": the text at `offset` (from the tag that holds it when that starts on the same
/// line) up to the end of its line, at most 40 characters; " at the end of the text" past the end
std::string snippetAt(const std::string& text, std::size_t offset);

}  // namespace bondsim::scene::detail
