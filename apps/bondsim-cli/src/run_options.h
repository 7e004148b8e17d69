#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "bondsim/dae/parameter_changes.h"

namespace bondsim::cli {

/// Everything `bondsim-cli info` and `run` read from their command lines.
struct RunOptions {
  std::string model;                          ///< the model file
  std::optional<double> endTime;              ///< --t-end [s]
  std::optional<double> outputInterval;       ///< --output-interval [s]
  std::optional<double> maxStep;              ///< --max-step [s]
  std::optional<double> initialStep;          ///< --initial-step [s]
  std::optional<double> relTol;               ///< --rtol
  std::optional<double> absTol;               ///< --atol
  std::map<std::string, double> overrides;    ///< --set NAME=VALUE
  std::vector<dae::ParameterChange> changes;  ///< --change TIME:NAME=VALUE, in command-line order
  bool denseJacobian = false;                 ///< --jacobian dq-dense
  bool suppressAlgebraic = false;  ///< --suppress-alg: no error test on algebraic unknowns
  bool eventRows = false;          ///< --event-rows: a row before and after each event
  bool allowNonfinite = false;     ///< --allow-nonfinite: run on through NaN and inf
  bool eliminate = true;           ///< --no-eliminate turns trivial-equation removal off
  bool reduceIndex = true;         ///< --no-index-reduction leaves an index-2 DAE as it is
  bool energy = false;  ///< --energy: energy columns in the CSV and the balance on stderr
  std::string csv;      ///< --out FILE
  std::string plot;     ///< --plot FILE
  std::vector<std::string> plotXY;    ///< --plot-xy X:Y[,X:Y...] pairs for --plot
  std::string plotSize = "1000x600";  ///< --plot-size WxH
  bool json = false;                  ///< --json (info)
  bool timings = false;               ///< --timings (info): time and work of each pass
  bool quiet = false;                 ///< --quiet: no progress or statistics
  bool connect = false;               ///< --connect [NAME]: drive a bondsim3d viewer
  std::string channel;                ///< the channel NAME ("" = the default)
  double fps = 20.0;                  ///< --fps: frames per simulated second
  std::string pace = "realtime";      ///< --pace realtime|fast
  std::string onViewerLost = "stop";  ///< --on-viewer-lost stop|continue
  double connectTimeout = 10.0;       ///< --connect-timeout: wait for a viewer this long [s]
  double viewerTimeout = 0.75;        ///< --viewer-timeout: a frame unanswered this long = lost [s]
};

/// Parses the arguments after the command word; returns an error text or nullopt.
/// `command` is "info" or "run" and decides which options are allowed.
std::optional<std::string> parseRunOptions(const std::string& command,
                                           const std::vector<std::string>& args, RunOptions& out);

}  // namespace bondsim::cli
