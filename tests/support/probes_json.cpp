#include "probes_json.h"

#include <charconv>
#include <regex>
#include <stdexcept>

namespace bondsim::testing {

namespace {

double number(const std::string& text) {
  double v = 0.0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size()) {
    throw std::runtime_error("not a number in the probes JSON: '" + text + "'");
  }
  return v;
}

}  // namespace

std::map<std::string, std::array<double, 3>> parseProbesJson(const std::string& json) {
  std::map<std::string, std::array<double, 3>> out;
  const std::regex entry(
      R"re(\{"path": "([^"]+)", "world": \[([^,\]]+), ([^,\]]+), ([^,\]]+)\]\})re");
  for (auto it = std::sregex_iterator(json.begin(), json.end(), entry);
       it != std::sregex_iterator(); ++it) {
    out[(*it)[1]] = {number((*it)[2]), number((*it)[3]), number((*it)[4])};
  }
  return out;
}

}  // namespace bondsim::testing
