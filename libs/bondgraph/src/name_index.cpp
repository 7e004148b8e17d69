#include "name_index.h"

#include <atomic>

namespace bondsim::bondgraph::detail {

namespace {
std::atomic<long long> probeCount{0};
}  // namespace

std::optional<int> NameIndex::add(std::string_view name, int line) {
  probeCount.fetch_add(1, std::memory_order_relaxed);
  const auto [it, added] = lines_.try_emplace(std::string(name), line);
  if (added) return std::nullopt;
  return it->second;
}

long long NameIndex::probes() {
  return probeCount.load(std::memory_order_relaxed);
}

}  // namespace bondsim::bondgraph::detail
