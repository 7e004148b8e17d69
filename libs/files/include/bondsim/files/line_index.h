#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace bondsim::files {

/// Maps byte offsets of a text to 1-based line numbers, counting LF, CRLF and a lone CR each as
/// one line end (so a file saved with old Mac line ends reports real lines, not line 1).
class LineIndex {
 public:
  /// Indexes `text` (the same bytes whose offsets lineOf() is given).
  explicit LineIndex(std::string_view text);
  /// The 1-based line of byte `offset`; 0 for a negative offset.
  int lineOf(std::ptrdiff_t offset) const;

 private:
  std::vector<std::size_t> lineStarts_;  // byte offset of each line's first byte
};

/// Why `text` must be refused for what it starts with, or nullopt: a second UTF-8 byte order
/// mark after the first ("the text starts with two byte order marks").
std::optional<std::string> leadingBomProblem(std::string_view text);

}  // namespace bondsim::files
