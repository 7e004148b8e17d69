#include "bondsim/scene/values.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "colour_names.h"

namespace bondsim::scene {

namespace {

bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

// splits on runs of whitespace
std::vector<std::string_view> splitWords(std::string_view text) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && isSpace(text[i])) ++i;
    const std::size_t start = i;
    while (i < text.size() && !isSpace(text[i])) ++i;
    if (i > start) words.push_back(text.substr(start, i - start));
  }
  return words;
}

}  // namespace

std::string formatNumber(double value) {
  if (value == 0.0) return "0";  // also folds -0 to 0 for stable files
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string formatVec3(const Vec3& v) {
  return formatNumber(v.x) + " " + formatNumber(v.y) + " " + formatNumber(v.z);
}

std::optional<double> parseNumber(std::string_view text) {
  if (text.empty()) return std::nullopt;
  // from_chars rejects a leading '+', accept it as people write it
  if (text.front() == '+') text.remove_prefix(1);
  double value = 0.0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  if (result.ec != std::errc() || result.ptr != text.data() + text.size()) return std::nullopt;
  if (!std::isfinite(value)) return std::nullopt;
  return value;
}

std::optional<long long> parseInteger(std::string_view text) {
  if (text.empty()) return std::nullopt;
  if (text.front() == '+') text.remove_prefix(1);
  long long value = 0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  if (result.ec != std::errc() || result.ptr != text.data() + text.size()) return std::nullopt;
  return value;
}

std::optional<std::vector<double>> parseNumberList(std::string_view text) {
  std::vector<double> out;
  for (std::string_view word : splitWords(text)) {
    const auto v = parseNumber(word);
    if (!v) return std::nullopt;
    out.push_back(*v);
  }
  return out;
}

std::optional<Vec3> parseVec3(std::string_view text) {
  const auto list = parseNumberList(text);
  if (!list || list->size() != 3) return std::nullopt;
  return Vec3{(*list)[0], (*list)[1], (*list)[2]};
}

std::optional<Vec3> unitAxis(const Vec3& axis) {
  const double length = std::hypot(axis.x, axis.y, axis.z);
  if (!std::isfinite(length) || !(length >= kMinAxisLength)) return std::nullopt;
  return Vec3{axis.x / length, axis.y / length, axis.z / length};
}

std::optional<Colour> parseColour(std::string_view text) {
  const auto words = splitWords(text);
  if (words.size() == 1) {
    std::string lower(words[0]);
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c + 32) : c; });
    const auto table = detail::namedColours();
    const auto it = std::lower_bound(
        table.begin(), table.end(), lower,
        [](const detail::NamedColour& a, const std::string& b) { return a.name < b; });
    if (it == table.end() || it->name != lower) return std::nullopt;
    return Colour{((it->rgb >> 16) & 0xFF) / 255.0, ((it->rgb >> 8) & 0xFF) / 255.0,
                  (it->rgb & 0xFF) / 255.0};
  }
  const auto rgb = parseVec3(text);
  if (!rgb) return std::nullopt;
  for (double c : {rgb->x, rgb->y, rgb->z}) {
    if (c < 0.0 || c > 1.0) return std::nullopt;
  }
  return Colour{rgb->x, rgb->y, rgb->z};
}

const std::vector<std::string>& colourNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& c : detail::namedColours()) out.emplace_back(c.name);
    return out;
  }();
  return names;
}

}  // namespace bondsim::scene
