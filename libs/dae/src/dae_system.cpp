#include "bondsim/dae/dae_system.h"

#include <stdexcept>

namespace bondsim::dae {

const SparsePattern& DaeSystem::jacobianPattern() const {
  throw std::logic_error("DaeSystem: this system provides no Jacobian pattern");
}

void DaeSystem::jacobian(double, std::span<const double>, std::span<const double>, double,
                         std::span<double>) const {
  throw std::logic_error("DaeSystem: this system provides no analytic Jacobian");
}

std::string DaeSystem::unknownName(std::size_t i) const {
  return "w[" + std::to_string(i) + "]";
}

std::string DaeSystem::equationName(std::size_t i) const {
  return "F[" + std::to_string(i) + "]";
}

std::string DaeSystem::quadratureName(std::size_t i) const {
  return "q[" + std::to_string(i) + "]";
}

void DaeSystem::roots(double, std::span<const double>, std::span<const double>,
                      std::span<double>) const {}

void DaeSystem::initialQuadratures(std::span<double>) const {}

void DaeSystem::quadratureRates(double, std::span<const double>, std::span<const double>,
                                std::span<double>) const {}

void DaeSystem::setQuadratures(std::span<const double>) {}

RootResponse DaeSystem::onRoot(double, std::span<const int>, std::span<double>, std::span<double>) {
  return RootResponse::kContinue;
}

}  // namespace bondsim::dae

namespace bondsim::dae {

bool DaeSystem::eventDue(double, std::span<const double>, std::span<const double>) const {
  return false;
}

}  // namespace bondsim::dae
