#include "sweep_spec.h"

#include <charconv>
#include <cmath>
#include <random>
#include <sstream>

#include "csv_writer.h"

namespace bondsim::cli {

namespace {

// parameter names as --set takes them: letters, digits, '_' and '.', not starting with a digit
bool isParameterName(const std::string& name) {
  if (name.empty() || std::isdigit(static_cast<unsigned char>(name.front()))) return false;
  for (char c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '.') return false;
  }
  return true;
}

std::vector<std::string> split(const std::string& text, char by) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, by);) parts.push_back(part);
  if (!text.empty() && text.back() == by) parts.emplace_back();
  return parts;
}

}  // namespace

std::optional<std::string> parseGrid(const std::string& text, GridAxis& out) {
  const size_t eq = text.find('=');
  const std::string bad = "--grid expects NAME=FROM:TO:COUNT or NAME=V1,V2,..., got '" + text + "'";
  if (eq == std::string::npos || !isParameterName(text.substr(0, eq))) return bad;
  out.name = text.substr(0, eq);
  out.values.clear();
  const std::string rest = text.substr(eq + 1);
  const auto range = split(rest, ':');
  if (range.size() == 3) {
    const auto from = parseFiniteNumber(range[0]), to = parseFiniteNumber(range[1]);
    int count = 0;
    const auto [end, ec] =
        std::from_chars(range[2].data(), range[2].data() + range[2].size(), count);
    if (!from || !to || ec != std::errc() || end != range[2].data() + range[2].size() ||
        count < 1 || count > 100000 || (count == 1 && *from != *to)) {
      return bad;
    }
    for (int k = 0; k < count; ++k) {
      out.values.push_back(count == 1 ? *from : *from + (*to - *from) * k / (count - 1));
    }
    return std::nullopt;
  }
  for (const std::string& item : split(rest, ',')) {
    const auto v = parseFiniteNumber(item);
    if (!v) return bad;
    out.values.push_back(*v);
  }
  return out.values.empty() ? std::optional<std::string>(bad) : std::nullopt;
}

std::optional<std::string> parseRandom(const std::string& text, RandomParameter& out) {
  const size_t eq = text.find('=');
  const std::string bad =
      "--random expects NAME=normal(MEAN,SD) or NAME=uniform(LO,HI), got '" + text + "'";
  if (eq == std::string::npos || !isParameterName(text.substr(0, eq)) || text.back() != ')') {
    return bad;
  }
  out.name = text.substr(0, eq);
  const std::string call = text.substr(eq + 1);
  const size_t open = call.find('(');
  if (open == std::string::npos) return bad;
  const std::string kind = call.substr(0, open);
  const auto args = split(call.substr(open + 1, call.size() - open - 2), ',');
  if ((kind != "normal" && kind != "uniform") || args.size() != 2) return bad;
  const auto a = parseFiniteNumber(args[0]), b = parseFiniteNumber(args[1]);
  if (!a || !b) return bad;
  out.normal = kind == "normal";
  out.a = *a;
  out.b = *b;
  if (out.normal ? out.b <= 0 : out.b <= out.a) {
    return "--random: " +
           std::string(out.normal ? "the standard deviation must be positive"
                                  : "uniform(LO,HI) needs LO < HI") +
           ", got '" + text + "'";
  }
  return std::nullopt;
}

std::vector<SweepRun> expandSweep(const std::vector<GridAxis>& grid,
                                  const std::vector<RandomParameter>& random, int samples,
                                  std::uint64_t seed) {
  std::size_t points = 1;
  for (const GridAxis& axis : grid) points *= axis.values.size();
  const int draws = random.empty() ? 1 : samples;
  std::mt19937_64 generator(seed);
  std::vector<SweepRun> runs;
  const std::size_t total = points * static_cast<std::size_t>(draws);
  const std::size_t width = std::max<std::size_t>(4, std::to_string(total).size());
  for (std::size_t p = 0; p < points; ++p) {
    for (int s = 0; s < draws; ++s) {
      SweepRun run;
      const std::string number = std::to_string(runs.size() + 1);
      run.id = "r" + std::string(width - number.size(), '0') + number;
      // the first axis varies slowest: mixed-radix digits of p
      std::size_t rest = p, stride = points;
      for (const GridAxis& axis : grid) {
        stride /= axis.values.size();
        run.sets.emplace_back(axis.name, axis.values[rest / stride]);
        rest %= stride;
      }
      for (const RandomParameter& r : random) {
        const double v = r.normal ? std::normal_distribution<double>(r.a, r.b)(generator)
                                  : std::uniform_real_distribution<double>(r.a, r.b)(generator);
        run.sets.emplace_back(r.name, v);
      }
      runs.push_back(std::move(run));
    }
  }
  return runs;
}

}  // namespace bondsim::cli
