#include <charconv>
#include <set>

#include "sweep_command.h"

namespace bondsim::cli {

std::optional<std::string> parseSweepOptions(const std::vector<std::string>& args,
                                             SweepOptions& out) {
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](std::string& into) -> std::optional<std::string> {
      if (i + 1 >= args.size()) return "option " + a + " needs a value";
      into = args[++i];
      return std::nullopt;
    };
    auto whole = [&](auto& into, long long low) -> std::optional<std::string> {
      std::string text;
      if (auto e = value(text)) return e;
      long long v = 0;
      const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
      if (ec != std::errc() || end != text.data() + text.size() || v < low || v > 1000000000) {
        return "option " + a + " expects a whole number of at least " + std::to_string(low) +
               ", got '" + text + "'";
      }
      into = static_cast<std::remove_reference_t<decltype(into)>>(v);
      return std::nullopt;
    };
    std::optional<std::string> err;
    std::string text;
    if (a == "--") {
      out.runArgs.assign(args.begin() + static_cast<long>(i) + 1, args.end());
      break;
    } else if (a == "--grid") {
      if (!(err = value(text))) err = parseGrid(text, out.grid.emplace_back());
    } else if (a == "--random") {
      if (!(err = value(text))) err = parseRandom(text, out.random.emplace_back());
    } else if (a == "--samples") {
      err = whole(out.samples, 1);
    } else if (a == "--seed") {
      err = whole(out.seed, 0);
    } else if (a == "--jobs") {
      err = whole(out.jobs, 1);
    } else if (a == "--out") {
      err = value(out.out);
    } else if (a == "--slurm") {
      out.slurm = true;
    } else if (a == "--serial") {
      out.serial = true;
    } else if (a == "--resume") {
      out.resume = true;
    } else if (a == "--quiet") {
      out.quiet = true;
    } else if (!a.empty() && a.front() == '-') {
      return "unknown option '" + a + "' for 'sweep' (see --help)";
    } else if (out.model.empty()) {
      out.model = a;
    } else {
      return "unexpected argument '" + a + "': one model file only";
    }
    if (err) return err;
  }
  if (out.out.empty()) return "'sweep' needs --out DIR";
  if (out.resume) {
    if (!out.model.empty() || !out.grid.empty() || !out.random.empty() || !out.runArgs.empty()) {
      return "--resume takes the sweep already in --out DIR: give no model, --grid or --random";
    }
    return std::nullopt;
  }
  if (out.model.empty()) return "'sweep' needs a model file";
  if (out.grid.empty() && out.random.empty()) return "'sweep' needs a --grid or a --random";
  std::set<std::string> names;
  for (const GridAxis& g : out.grid) {
    if (!names.insert(g.name).second) return "parameter '" + g.name + "' is swept twice";
  }
  for (const RandomParameter& r : out.random) {
    if (!names.insert(r.name).second) return "parameter '" + r.name + "' is swept twice";
  }
  return std::nullopt;
}

}  // namespace bondsim::cli
