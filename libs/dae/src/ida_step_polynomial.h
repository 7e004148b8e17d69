#pragma once

// IDA's interpolating polynomial over its last step, sampled once at six points so that w and
// w' can be evaluated cheaply anywhere in the step (degree <= 5 = IDA's highest order: exact)

#include <sundials/sundials_nvector.h>

#include <array>
#include <span>
#include <vector>

namespace bondsim::dae::detail {

/// The last step's polynomial w(t), evaluated by Lagrange interpolation of six samples.
class StepPolynomial {
 public:
  /// Number of samples; one more than IDA's highest order, 5.
  static constexpr int kSamples = 6;

  /// Storage for n unknowns.
  explicit StepPolynomial(std::size_t n);

  /// Samples IDA's polynomial over [tn - hu, tn] (IDAGetDky at six points); `scratch` is an
  /// N_Vector of length n. Returns the IDA flag of the first failing call, or 0.
  int sample(void* ida, N_Vector scratch);

  /// w(t) and w'(t) for t in the sampled step, for the unknowns listed in `only` (all if empty).
  void evaluate(double t, std::span<const std::size_t> only, std::span<double> w,
                std::span<double> wdot) const;

 private:
  std::size_t n_;
  std::array<double, kSamples> times_{};
  std::vector<double> values_;  // kSamples x n, row per sample
};

}  // namespace bondsim::dae::detail
