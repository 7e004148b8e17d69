#include "gauss_kronrod.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace bondsim::dae::detail {

namespace {

constexpr std::array<double, 8> kNodes15 = {
    0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
    0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
    0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
    0.207784955007898467600689403773245, 0.0};
constexpr std::array<double, 8> kKronrodWeights15 = {
    0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
    0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
    0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
    0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
constexpr std::array<double, 4> kGaussWeights7 = {
    0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
    0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

}  // namespace

const KronrodRule kKronrod15{kNodes15, kKronrodWeights15, kGaussWeights7};

void kronrodPanel(const KronrodRule& rule, const std::function<void(double, std::span<double>)>& f,
                  double a, double b, std::span<double> sum, std::span<double> error,
                  std::span<double> magnitude, std::vector<double>& scratch) {
  const std::size_t m = sum.size();
  const double centre = 0.5 * (a + b), half = 0.5 * (b - a);
  scratch.resize(m);
  std::fill(sum.begin(), sum.end(), 0.0);
  std::fill(error.begin(), error.end(), 0.0);  // the Gauss sum until the end
  std::fill(magnitude.begin(), magnitude.end(), 0.0);
  const std::size_t last = rule.nodes.size() - 1;
  for (std::size_t k = 0; k <= last; ++k) {
    for (const double side : {-1.0, 1.0}) {
      if (k == last && side > 0) break;  // the centre once
      f(centre + side * half * rule.nodes[k], scratch);
      for (std::size_t i = 0; i < m; ++i) {
        sum[i] += rule.kronrod[k] * scratch[i];
        magnitude[i] += rule.kronrod[k] * std::abs(scratch[i]);
        if (k % 2 == 1) error[i] += rule.gauss[k / 2] * scratch[i];
      }
    }
  }
  for (std::size_t i = 0; i < m; ++i) {
    sum[i] *= half;
    magnitude[i] *= std::abs(half);
    error[i] = std::abs(sum[i] - half * error[i]);
  }
}

}  // namespace bondsim::dae::detail
