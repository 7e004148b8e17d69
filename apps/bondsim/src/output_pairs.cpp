#include "output_pairs.h"

#include <cctype>

namespace bondsim::modeller {

namespace {

bool isName(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '.') return false;
  return true;
}

}  // namespace

std::optional<std::vector<OutputPair>> parseOutputPairs(const std::string& text,
                                                        std::string& error) {
  std::vector<OutputPair> pairs;
  std::string entry;
  // one entry per word between commas and spaces
  const auto flush = [&]() -> bool {
    if (entry.empty()) return true;
    const auto colon = entry.find(':');
    OutputPair p;
    if (colon != std::string::npos) p = {entry.substr(0, colon), entry.substr(colon + 1)};
    if (colon == std::string::npos || !isName(p.x) || !isName(p.y)) {
      error = "'" + entry + "' is not X:Y with two output names";
      return false;
    }
    pairs.push_back(p);
    entry.clear();
    return true;
  };
  for (char c : text) {
    if (c == ',' || std::isspace(static_cast<unsigned char>(c))) {
      if (!flush()) return std::nullopt;
    } else {
      entry += c;
    }
  }
  if (!flush()) return std::nullopt;
  return pairs;
}

std::string outputPairsText(const std::vector<OutputPair>& pairs) {
  std::string text;
  for (const auto& p : pairs) text += (text.empty() ? "" : ", ") + p.x + ":" + p.y;
  return text;
}

}  // namespace bondsim::modeller
