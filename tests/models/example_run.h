// running the example models of models/examples and checking their columns against references
#pragma once

#include <bondsim/dae/compiled_model.h>
#include <bondsim/dae/simulation.h>

#include <array>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace bondsim::models::test {

/// Every output row of one run of an example.
struct ExampleRun {
  std::vector<std::string> names;            ///< output names, CSV order
  std::vector<double> time;                  ///< per row [s]
  std::vector<std::vector<double>> outputs;  ///< per row, names order
  dae::SimulationResult result;              ///< the run's statistics
  dae::ModelInfo info;                       ///< what the compiler made of the model
  double rtol = 0.0;                         ///< the file's relative tolerance
  bool suppressAlgebraic = false;            ///< the file's suppress-alg

  /// The values of output `name` (a test failure and empty when there is none).
  std::vector<double> column(const std::string& name) const;
};

/// Compiles and runs models/examples/`file` (e.g. "hybrid/two_tanks.bgm") with the file's own
/// run settings, elimination on or off, up to `endTime` when positive.
ExampleRun runExample(const std::string& file, bool eliminate, double endTime = 0.0);

/// Checks column `name` against `exact(t)` at every row, within 10 rtol of `range`.
void expectFollows(const ExampleRun& run, const std::string& name,
                   const std::function<double(double)>& exact, double range);

/// Checks column `name` against `exact(row)`, within 10 rtol of the column's own range.
void expectFollowsRows(const ExampleRun& run, const std::string& name,
                       const std::function<double(std::size_t)>& exact);

/// Classical RK4 of x' = f(t, x) from 0 with step h, sampled at `times`.
template <std::size_t N>
std::vector<std::array<double, N>> rk4(
    const std::function<std::array<double, N>(double, const std::array<double, N>&)>& f,
    std::array<double, N> x, double h, const std::vector<double>& times) {
  std::vector<std::array<double, N>> out;
  double t = 0.0;
  const auto axpy = [](const std::array<double, N>& a, double s, const std::array<double, N>& b) {
    std::array<double, N> r{};
    for (std::size_t i = 0; i < N; ++i) r[i] = a[i] + s * b[i];
    return r;
  };
  for (double target : times) {
    while (t < target - 1e-12) {
      const double step = std::min(h, target - t);
      const auto k1 = f(t, x);
      const auto k2 = f(t + step / 2, axpy(x, step / 2, k1));
      const auto k3 = f(t + step / 2, axpy(x, step / 2, k2));
      const auto k4 = f(t + step, axpy(x, step, k3));
      for (std::size_t i = 0; i < N; ++i)
        x[i] += step / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
      t += step;
    }
    out.push_back(x);
  }
  return out;
}

}  // namespace bondsim::models::test
