// helpers of the XML readers: line numbers of byte offsets, line ends, error snippets
#pragma once

#include <bondsim/files/line_index.h>

#include <algorithm>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace bondsim::scene::detail {

/// maps byte offsets of one text to 1-based line numbers (LF, CRLF and a lone CR end a line)
using LineIndex = files::LineIndex;

/// `xml` with CRLF turned into LF, so that a parser's byte offsets match the counted lines
std::string normaliseLineEnds(std::string_view xml);

/// " near '<text>'": the text at `offset` (from the tag that holds it when that starts on the same
/// line) up to the end of its line, at most 40 characters; " at the end of the text" past the end
std::string snippetAt(const std::string& text, std::size_t offset);

}  // namespace bondsim::scene::detail
