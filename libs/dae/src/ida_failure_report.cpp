#include "ida_failure_report.h"

#include <ida/ida.h>
#include <nvector/nvector_serial.h>

#include <cmath>
#include <exception>
#include <span>

#include "ida_diagnostics.h"

namespace bondsim::dae::detail {

TriedStep residualsOfTriedStep(void* ida, const DaeSystem& system, std::size_t n,
                               std::size_t count) {
  TriedStep tried;
  N_Vector y = nullptr;
  N_Vector yp = nullptr;
  double tn = 0.0, h = 0.0;
  if (IDAGetCurrentY(ida, &y) != IDA_SUCCESS || IDAGetCurrentYp(ida, &yp) != IDA_SUCCESS ||
      IDAGetCurrentTime(ida, &tn) != IDA_SUCCESS || IDAGetCurrentStep(ida, &h) != IDA_SUCCESS ||
      y == nullptr || yp == nullptr || N_VGetArrayPointer(y) == nullptr ||
      N_VGetArrayPointer(yp) == nullptr) {
    return tried;
  }
  tried.time = tn + h;
  std::vector<double> r(n, 0.0);
  try {
    system.residual(tried.time, {N_VGetArrayPointer(y), n}, {N_VGetArrayPointer(yp), n}, r);
  } catch (const std::exception&) {
    return tried;  // reported through the callback failure
  }
  tried.equations = largestEntries(
      r, [&](std::size_t i) { return system.equationName(i); }, count);
  for (auto& suspect : tried.equations) suspect.value = std::abs(suspect.value);
  return tried;
}

}  // namespace bondsim::dae::detail
