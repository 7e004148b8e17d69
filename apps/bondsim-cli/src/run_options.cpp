#include "run_options.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <sstream>

#include "bondsim/ipc/channel_name.h"
#include "csv_writer.h"

namespace bondsim::cli {

namespace {

constexpr int kMaxTimeoutSeconds = 1000000;  // 11.6 days

// channel names are words of letters, digits, '-' and '_' (at most ipc::kMaxChannelNameLength)
bool isChannelWord(const std::string& word) {
  if (word.empty()) return false;
  for (char c : word) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') return false;
  }
  return word.front() != '-';
}

}  // namespace

std::optional<std::string> parseRunOptions(const std::string& command,
                                           const std::vector<std::string>& args, RunOptions& out) {
  const bool run = command == "run";
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](std::string& into) -> std::optional<std::string> {
      if (i + 1 >= args.size()) return "option " + a + " needs a value";
      into = args[++i];
      return std::nullopt;
    };
    // a positive number option
    auto number = [&](std::optional<double>& into, bool positive) -> std::optional<std::string> {
      std::string text;
      if (auto err = value(text)) return err;
      const auto v = parseFiniteNumber(text);
      if (!v || (positive && *v <= 0.0) || *v < 0.0) {
        return "option " + a + " expects a " + (positive ? "positive" : "non-negative") +
               " number, got '" + text + "'";
      }
      into = *v;
      return std::nullopt;
    };
    std::optional<std::string> err;
    if (a == "--set") {
      std::string text;
      if ((err = value(text))) return err;
      const size_t eq = text.find('=');
      const auto v =
          eq == std::string::npos ? std::nullopt : parseFiniteNumber(text.substr(eq + 1));
      if (eq == std::string::npos || eq == 0 || !v) {
        return "--set expects NAME=VALUE with a number, got '" + text + "'";
      }
      out.overrides[text.substr(0, eq)] = *v;
    } else if (run && a == "--change") {
      std::string text, problem;
      if ((err = value(text))) return err;
      const auto change = dae::parseParameterChange(text, problem);
      if (!change) return "--change " + problem;
      out.changes.push_back(*change);
    } else if (a == "--no-eliminate") {
      out.eliminate = false;
    } else if (a == "--no-index-reduction") {
      out.reduceIndex = false;
    } else if (a == "--json" && !run) {
      out.json = true;
    } else if (a == "--timings" && !run) {
      out.timings = true;
    } else if (run && a == "--t-end") {
      err = number(out.endTime, true);
    } else if (run && a == "--output-interval") {
      err = number(out.outputInterval, true);
    } else if (run && a == "--max-step") {
      err = number(out.maxStep, false);
    } else if (run && a == "--initial-step") {
      err = number(out.initialStep, false);
    } else if (run && a == "--rtol") {
      err = number(out.relTol, true);
    } else if (run && a == "--atol") {
      err = number(out.absTol, true);
    } else if (run && a == "--jacobian") {
      std::string mode;
      if ((err = value(mode))) return err;
      if (mode != "analytic" && mode != "dq-dense") {
        return "--jacobian expects analytic or dq-dense, got '" + mode + "'";
      }
      out.denseJacobian = mode == "dq-dense";
    } else if (run && a == "--suppress-alg") {
      out.suppressAlgebraic = true;
    } else if (run && a == "--energy") {
      out.energy = true;
    } else if (run && a == "--event-rows") {
      out.eventRows = true;
    } else if (run && a == "--allow-nonfinite") {
      out.allowNonfinite = true;
    } else if (run && a == "--out") {
      err = value(out.csv);
    } else if (run && a == "--plot") {
      err = value(out.plot);
    } else if (run && a == "--plot-xy") {
      std::string text;
      if ((err = value(text))) return err;
      std::stringstream list(text);
      for (std::string pair; std::getline(list, pair, ',');) out.plotXY.push_back(pair);
    } else if (run && a == "--plot-size") {
      err = value(out.plotSize);
    } else if (run && a == "--connect") {
      out.connect = true;
      // an optional channel name: a plain word that is not the model file
      if (i + 1 < args.size() && isChannelWord(args[i + 1])) {
        out.channel = args[++i];
        if (out.channel.size() > ipc::kMaxChannelNameLength) {
          return "--connect: the channel name '" + out.channel + "' has " +
                 std::to_string(out.channel.size()) + " characters, more than the " +
                 std::to_string(ipc::kMaxChannelNameLength) + " allowed";
        }
      }
    } else if (run && a == "--fps") {
      std::optional<double> fps;
      if ((err = number(fps, true))) return err;
      out.fps = *fps;
    } else if (run && (a == "--connect-timeout" || a == "--viewer-timeout")) {
      std::optional<double> seconds;
      if ((err = number(seconds, true))) return err;
      // milliseconds in a long, with room to spare
      if (*seconds > kMaxTimeoutSeconds) {
        return "option " + a + " expects at most " + std::to_string(kMaxTimeoutSeconds) +
               " seconds, got '" + args[i] + "'";
      }
      (a == "--connect-timeout" ? out.connectTimeout : out.viewerTimeout) = *seconds;
    } else if (run && a == "--pace") {
      if ((err = value(out.pace))) return err;
      if (out.pace != "realtime" && out.pace != "fast") {
        return "--pace expects realtime or fast, got '" + out.pace + "'";
      }
    } else if (run && a == "--on-viewer-lost") {
      if ((err = value(out.onViewerLost))) return err;
      if (out.onViewerLost != "stop" && out.onViewerLost != "continue") {
        return "--on-viewer-lost expects stop or continue, got '" + out.onViewerLost + "'";
      }
    } else if (run && a == "--quiet") {
      out.quiet = true;
    } else if (!a.empty() && a.front() == '-') {
      return "unknown option '" + a + "' for '" + command + "' (see --help)";
    } else if (out.model.empty()) {
      out.model = a;
    } else {
      return "unexpected argument '" + a + "': one model file only";
    }
    if (err) return err;
  }
  if (out.model.empty()) return "'" + command + "' needs a model file";
  return std::nullopt;
}

}  // namespace bondsim::cli
