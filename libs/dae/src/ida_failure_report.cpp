#include "ida_failure_report.h"

#include <ida/ida.h>
#include <nvector/nvector_serial.h>

#include <cmath>
#include <exception>
#include <span>

#include "ida_diagnostics.h"

namespace bondsim::dae::detail {

std::vector<Suspect> residualsAtLastIterate(void* ida, const DaeSystem& system, std::size_t n,
                                            double t, std::size_t count) {
  N_Vector y = nullptr;
  N_Vector yp = nullptr;
  if (IDAGetCurrentY(ida, &y) != IDA_SUCCESS || IDAGetCurrentYp(ida, &yp) != IDA_SUCCESS ||
      y == nullptr || yp == nullptr || N_VGetArrayPointer(y) == nullptr ||
      N_VGetArrayPointer(yp) == nullptr) {
    return {};
  }
  std::vector<double> r(n, 0.0);
  try {
    system.residual(t, {N_VGetArrayPointer(y), n}, {N_VGetArrayPointer(yp), n}, r);
  } catch (const std::exception&) {
    return {};  // reported through the callback failure
  }
  std::vector<Suspect> suspects = largestEntries(
      r, [&](std::size_t i) { return system.equationName(i); }, count);
  for (auto& suspect : suspects) suspect.value = std::abs(suspect.value);
  return suspects;
}

}  // namespace bondsim::dae::detail
