#include "xml_text.h"

namespace bondsim::scene::detail {

// CRLF becomes LF so that pugixml's offsets match the text we count lines in
std::string normaliseLineEnds(std::string_view xml) {
  std::string out;
  out.reserve(xml.size());
  for (std::size_t i = 0; i < xml.size(); ++i) {
    if (xml[i] == '\r' && i + 1 < xml.size() && xml[i + 1] == '\n') continue;
    out.push_back(xml[i]);
  }
  return out;
}

// " near '</joint>'": the text where pugixml stopped, up to the end of its line
std::string snippetAt(const std::string& text, std::size_t offset) {
  if (offset >= text.size()) return " at the end of the text";
  // start at the tag that holds the error when it begins on the same line
  const std::size_t tagStart = text.rfind('<', offset);
  if (tagStart != std::string::npos && text.find('\n', tagStart) >= offset) offset = tagStart;
  std::size_t end = text.find('\n', offset);
  if (end == std::string::npos) end = text.size();
  end = std::min(end, offset + 40);
  return " near '" + text.substr(offset, end - offset) + "'";
}

}  // namespace bondsim::scene::detail
