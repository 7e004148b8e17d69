// the compiler's record of its passes: wall time and work (expression nodes walked, matching
// entries read) of each, for `bondsim-cli info --timings` and the complexity tests
#pragma once

#include <chrono>
#include <string>
#include <vector>

#include "bondsim/dae/compiled_model.h"

namespace bondsim::dae::compiler {

/// Splits a compile into named passes: each mark() closes the pass that ran since the last one.
class PassLog {
 public:
  /// Starts the clock and the work count of the first pass.
  PassLog();
  /// Records the pass that ran since the previous mark (or the start) as `name`.
  void mark(std::string name);
  /// The passes recorded so far, in order.
  const std::vector<PassTiming>& passes() const { return passes_; }

 private:
  std::chrono::steady_clock::time_point since_;
  long long workSince_;
  std::vector<PassTiming> passes_;
};

/// Work done so far in this process: expression nodes walked plus matching entries read.
long long compilerWork();

}  // namespace bondsim::dae::compiler
