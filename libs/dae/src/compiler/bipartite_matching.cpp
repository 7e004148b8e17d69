#include "bipartite_matching.h"

#include <algorithm>
#include <atomic>
#include <limits>

namespace bondsim::dae::compiler {

namespace {

std::atomic<long long> visited{0};

constexpr std::size_t kFar = std::numeric_limits<std::size_t>::max();

struct Matcher {
  const std::vector<std::vector<std::size_t>>& rows;
  std::vector<long> eqToVar, varToEq;
  std::vector<std::size_t> layer, next, queue, stack;
  std::size_t visits = 0;  // incidence entries read

  // layers of equations by alternating distance from the free ones; true if a free unknown is
  // reachable (an augmenting path exists)
  bool buildLayers() {
    queue.clear();
    for (std::size_t e = 0; e < rows.size(); ++e) {
      layer[e] = eqToVar[e] < 0 ? 0 : kFar;
      if (eqToVar[e] < 0) queue.push_back(e);
    }
    bool reachable = false;
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const std::size_t e = queue[head];
      for (std::size_t v : rows[e]) {
        ++visits;
        const long m = varToEq[v];
        if (m < 0) {
          reachable = true;
        } else if (layer[static_cast<std::size_t>(m)] == kFar) {
          layer[static_cast<std::size_t>(m)] = layer[e] + 1;
          queue.push_back(static_cast<std::size_t>(m));
        }
      }
    }
    return reachable;
  }

  // one augmenting path from the free equation `start` along increasing layers, depth first
  // without recursion; each equation's `next` only moves forward within a phase
  void augmentFrom(std::size_t start) {
    stack.assign(1, start);
    while (!stack.empty()) {
      const std::size_t e = stack.back();
      if (next[e] == rows[e].size()) {
        layer[e] = kFar;  // a dead end for the rest of the phase
        stack.pop_back();
        if (!stack.empty()) ++next[stack.back()];
        continue;
      }
      const std::size_t v = rows[e][next[e]];
      ++visits;
      const long m = varToEq[v];
      if (m < 0) {
        for (std::size_t k = stack.size(); k-- > 0;) {
          const std::size_t eq = stack[k];
          const std::size_t var = rows[eq][next[eq]];
          eqToVar[eq] = static_cast<long>(var);
          varToEq[var] = static_cast<long>(eq);
        }
        return;
      }
      if (layer[static_cast<std::size_t>(m)] == layer[e] + 1) {
        stack.push_back(static_cast<std::size_t>(m));
      } else {
        ++next[e];
      }
    }
  }
};

}  // namespace

std::vector<long> maximumMatching(const std::vector<std::vector<std::size_t>>& rows,
                                  std::size_t unknowns) {
  Matcher m{rows, std::vector<long>(rows.size(), -1), std::vector<long>(unknowns, -1),
            std::vector<std::size_t>(rows.size()), std::vector<std::size_t>(rows.size()), {}, {}};
  // greedy start: each equation takes its first free unknown
  for (std::size_t e = 0; e < rows.size(); ++e) {
    for (std::size_t v : rows[e]) {
      ++m.visits;
      if (m.varToEq[v] < 0) {
        m.varToEq[v] = static_cast<long>(e);
        m.eqToVar[e] = static_cast<long>(v);
        break;
      }
    }
  }
  // phases of shortest augmenting paths until none is left
  while (m.buildLayers()) {
    std::fill(m.next.begin(), m.next.end(), 0);
    for (std::size_t e = 0; e < rows.size(); ++e) {
      if (m.eqToVar[e] < 0 && m.layer[e] == 0) m.augmentFrom(e);
    }
  }
  visited.fetch_add(static_cast<long long>(m.visits), std::memory_order_relaxed);
  return m.eqToVar;
}

long long matchingVisits() {
  return visited.load(std::memory_order_relaxed);
}

}  // namespace bondsim::dae::compiler
