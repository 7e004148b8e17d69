#include "ida_step_polynomial.h"

#include <ida/ida.h>
#include <nvector/nvector_serial.h>

#include <algorithm>

namespace bondsim::dae::detail {

StepPolynomial::StepPolynomial(std::size_t n) : n_(n), values_(kSamples * n, 0.0) {}

int StepPolynomial::sample(void* ida, N_Vector scratch) {
  sunrealtype tn = 0.0, hu = 0.0;
  if (int flag = IDAGetCurrentTime(ida, &tn); flag != IDA_SUCCESS) return flag;
  if (int flag = IDAGetLastStep(ida, &hu); flag != IDA_SUCCESS) return flag;
  const double* data = N_VGetArrayPointer(scratch);
  for (int j = 0; j < kSamples; ++j) {
    // equally spaced over the step, both ends included
    times_[j] = j == kSamples - 1 ? tn : tn - hu + hu * j / (kSamples - 1);
    if (int flag = IDAGetDky(ida, times_[j], 0, scratch); flag != IDA_SUCCESS) return flag;
    std::copy(data, data + n_, values_.begin() + static_cast<long>(j * n_));
  }
  return 0;
}

void StepPolynomial::evaluate(double t, std::span<const std::size_t> only, std::span<double> w,
                              std::span<double> wdot) const {
  // Lagrange weights of the value and of the slope at t
  std::array<double, kSamples> value{}, slope{};
  for (int j = 0; j < kSamples; ++j) {
    double basis = 1.0, derivative = 0.0;
    for (int m = 0; m < kSamples; ++m) {
      if (m == j) continue;
      const double scale = 1.0 / (times_[j] - times_[m]);
      derivative = derivative * (t - times_[m]) * scale + basis * scale;
      basis *= (t - times_[m]) * scale;
    }
    value[j] = basis;
    slope[j] = derivative;
  }
  const auto one = [&](std::size_t i) {
    double v = 0.0, d = 0.0;
    for (int j = 0; j < kSamples; ++j) {
      const double x = values_[j * n_ + i];
      v += value[j] * x;
      d += slope[j] * x;
    }
    w[i] = v;
    wdot[i] = d;
  };
  if (only.empty()) {
    for (std::size_t i = 0; i < n_; ++i) one(i);
  } else {
    for (std::size_t i : only) one(i);
  }
}

}  // namespace bondsim::dae::detail
