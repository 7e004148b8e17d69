#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace bondsim::dae {

class ModelDae;

/// A live parameter change asked for: from `time` on, `name` holds `value`.
struct ParameterChange {
  double time = 0.0;   ///< s; it takes effect at the first output time at or after it
  std::string name;    ///< a live parameter (CompileOptions::liveParameters), e.g. "Chassis.m"
  double value = 0.0;  ///< its new value [its units]
};

/// Reads "TIME:NAME=VALUE" (TIME in s, numbers in the C locale, e.g. "0.6:U=5"); on a bad
/// text, nullopt and `error` says what is wrong, quoting the text ("expects TIME:NAME=VALUE, got
/// 'x'", "'a:U=5': the time 'a' is not a number of seconds", "... is not a finite number").
std::optional<ParameterChange> parseParameterChange(const std::string& text, std::string& error);

/// A change as it was applied: the output time at which the solver restarted with it.
struct AppliedChange {
  double time = 0.0;      ///< s, the output row's time (its row holds the values before)
  std::string name;       ///< the live parameter
  double value = 0.0;     ///< the new value
  double previous = 0.0;  ///< the value it replaced
};

/// The changes of one run, applied at output rows: the one mechanism behind `bondsim-cli run
/// --change` and the modeller's Parameters dock (docs/modelling-semantics.md, "Live parameters").
class ParameterSchedule {
 public:
  /// Queues a change (kept in time order, ties in the order added).
  void add(ParameterChange change);
  /// At the output row at `rowTime` [s]: sets every queued change due by then (time <=
  /// rowTime + 1e-9 max(1, |rowTime|)) through ModelDae::setLiveParameter, so the solver
  /// restarts there; returns them. Throws std::out_of_range naming a name that is not live.
  std::vector<AppliedChange> applyDue(double rowTime, ModelDae& system);
  /// Changes not applied yet.
  std::size_t pending() const { return queue_.size(); }

 private:
  std::vector<ParameterChange> queue_;
};

}  // namespace bondsim::dae
