#include <cstdio>
#include <cstdlib>

#include "fuzz_target.h"

namespace bondsim::fuzz {

void fuzzCheck(bool ok, std::string_view what) {
  if (ok) return;
  std::fprintf(stderr, "fuzz check failed: %.*s\n", static_cast<int>(what.size()), what.data());
  std::abort();
}

}  // namespace bondsim::fuzz
