#include "pass_log.h"

#include <bondsim/expr/substitute.h>

#include "bipartite_matching.h"

namespace bondsim::dae::compiler {

long long compilerWork() {
  return expr::walkedNodes() + matchingVisits();
}

PassLog::PassLog() : since_(std::chrono::steady_clock::now()), workSince_(compilerWork()) {}

void PassLog::mark(std::string name) {
  const auto now = std::chrono::steady_clock::now();
  const long long work = compilerWork();
  passes_.push_back({std::move(name), std::chrono::duration<double>(now - since_).count(),
                     work - workSince_});
  since_ = now;
  workSince_ = work;
}

}  // namespace bondsim::dae::compiler
