#include "bondsim/dae/model_dae.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "algebraic_start.h"
#include "compiled_data.h"

namespace bondsim::dae {

using compiler::EventKind;

namespace {

// sector bounds of mod's k (C fmod: k = trunc(a/b), so k = 0 spans (-1, 1))
void modBounds(double k, double& low, double& high) {
  low = k > 0 ? k : (k < 0 ? k - 1.0 : -1.0);
  high = k > 0 ? k + 1.0 : (k < 0 ? k : 1.0);
}

}  // namespace

ModelDae::ModelDae(const CompiledModel& model)
    : model_(model), slots_(model.data().slotCount, 0.0) {
  scratch_.resize(std::max({model.data().arguments.outputCount(),
                            model.data().startValues.outputCount(), std::size_t{1}}));
}

std::size_t ModelDae::size() const {
  return model_.data().n;
}

std::vector<bool> ModelDae::differentialMask() const {
  std::vector<bool> mask(size(), false);
  std::fill(mask.begin(), mask.begin() + static_cast<long>(model_.data().states), true);
  return mask;
}

std::vector<bool> ModelDae::errorControlMask() const {
  return model_.data().errorControlled;
}

std::size_t ModelDae::quadratureCount() const {
  return model_.data().quadratureNames.size();
}

void ModelDae::initialQuadratures(std::span<double> q) const {
  const auto& start = model_.data().quadratureInitial;
  std::copy(start.begin(), start.end(), q.begin());
}

void ModelDae::quadratureRates(double t, std::span<const double> w, std::span<const double> wdot,
                               std::span<double> rates) const {
  load(t, w, wdot);
  run(model_.data().quadratureRates, Tape::kQuadratures, rates);
}

std::vector<std::size_t> ModelDae::quadratureInputs() const {
  return model_.data().quadratureInputs;
}

void ModelDae::setQuadratures(std::span<const double> q) {
  std::copy(q.begin(), q.end(), slots_.begin() + static_cast<long>(model_.data().quadratureBase));
}

void ModelDae::resetDiscreteState() {
  events_ = 0;
}

void ModelDae::setStartTime(double t0) {
  startTime_ = t0;
}

void ModelDae::run(const expr::Program& program, Tape tape, std::span<double> out) const {
  auto& ws = workspaces_[static_cast<std::size_t>(tape)];
  if (ws.empty()) ws = program.makeWorkspace();
  program.evaluate(slots_, out, ws);
}

void ModelDae::load(double t, std::span<const double> w, std::span<const double> wdot) const {
  const auto& d = model_.data();
  std::copy(w.begin(), w.end(), slots_.begin());
  std::copy(wdot.begin(), wdot.end(), slots_.begin() + static_cast<long>(d.n));
  slots_[d.timeSlot] = t;
}

void ModelDae::initialiseDiscrete(std::span<const double> w) const {
  const auto& d = model_.data();
  std::vector<double> zero(d.n, 0.0);
  load(startTime_, w, zero);
  run(d.arguments, Tape::kArguments, std::span<double>(scratch_.data(), d.arguments.outputCount()));
  for (const auto& ev : d.events) {
    const double a = scratch_[ev.argument];
    const double b = scratch_[ev.argument + 1];
    double& v = slots_[ev.value];
    switch (ev.kind) {
      case EventKind::Mod:
        v = b != 0.0 ? std::trunc(a / b) : 0.0;
        modBounds(v, slots_[ev.low], slots_[ev.high]);
        break;
      case EventKind::Floor:
        v = std::floor(a);
        break;
      case EventKind::Sign:
        v = a >= 0.0 ? 1.0 : -1.0;
        break;
      case EventKind::Less:
        v = a < b ? 1.0 : 0.0;
        break;
      case EventKind::Greater:
        v = a > b ? 1.0 : 0.0;
        break;
    }
  }
}

void ModelDae::initialValues(std::span<double> w, std::span<double> wdot) const {
  const auto& d = model_.data();
  std::copy(d.initial.begin(), d.initial.end(), w.begin());
  std::fill(wdot.begin(), wdot.end(), 0.0);
  std::copy(d.quadratureInitial.begin(), d.quadratureInitial.end(),
            slots_.begin() + static_cast<long>(d.quadratureBase));
  slots_[d.timeSlot] = startTime_;
  // states pinned by an algebraic equation start on it; then the discrete states
  for (int pass = 0; pass < 2; ++pass) {
    load(startTime_, w, wdot);
    run(d.startValues, Tape::kStart,
        std::span<double>(scratch_.data(), d.startValues.outputCount()));
    for (std::size_t i = 0; i < d.startTargets.size(); ++i) w[d.startTargets[i]] = scratch_[i];
  }
  // consistent algebraic values, with the held branches chosen from them
  initialiseDiscrete(w);
  for (int round = 0; round < 3; ++round) {
    if (!compiler::solveAlgebraicStart(*this, startTime_, d.states, w, wdot)) break;
    const std::vector<double> held(
        slots_.begin() + static_cast<long>(d.discreteBase),
        slots_.begin() + static_cast<long>(d.discreteBase + d.discreteCount));
    initialiseDiscrete(w);
    if (std::equal(held.begin(), held.end(), slots_.begin() + static_cast<long>(d.discreteBase)))
      break;
  }
}

void ModelDae::residual(double t, std::span<const double> w, std::span<const double> wdot,
                        std::span<double> r) const {
  load(t, w, wdot);
  run(model_.data().residual, Tape::kResidual, r);
}

const SparsePattern& ModelDae::jacobianPattern() const {
  return model_.data().pattern;
}

void ModelDae::jacobian(double t, std::span<const double> w, std::span<const double> wdot,
                        double cj, std::span<double> values) const {
  load(t, w, wdot);
  slots_[model_.data().cjSlot] = cj;
  run(model_.data().jacobian, Tape::kJacobian, values);
}

std::string ModelDae::unknownName(std::size_t i) const {
  return model_.unknownName(i);
}
std::string ModelDae::equationName(std::size_t i) const {
  return model_.equationName(i);
}
std::size_t ModelDae::rootCount() const {
  return model_.data().roots.outputCount();
}

void ModelDae::roots(double t, std::span<const double> w, std::span<const double> wdot,
                     std::span<double> g) const {
  load(t, w, wdot);
  run(model_.data().roots, Tape::kRoots, g);
}

RootResponse ModelDae::onRoot(double t, std::span<const int> found, std::span<double> w,
                              std::span<double> wdot) {
  const auto& d = model_.data();
  load(t, w, wdot);
  run(d.arguments, Tape::kArguments, std::span<double>(scratch_.data(), d.arguments.outputCount()));
  bool changed = false;
  for (const auto& ev : d.events) {
    const int first = found[ev.firstRoot];
    const int second = ev.roots > 1 ? found[ev.firstRoot + 1] : 0;
    if (first == 0 && second == 0) continue;
    double& v = slots_[ev.value];
    const double before = v;
    // a sector is left downward through its lower root, upward through its upper one; a root
    // in the other direction is the boundary just crossed (ignored)
    const double direction =
        ev.kind == EventKind::Mod && scratch_[ev.argument + 1] < 0 ? -1.0 : 1.0;
    const bool down = first != 0 && first * direction < 0;
    const bool up = second != 0 && second * direction > 0;
    switch (ev.kind) {
      case EventKind::Mod:
        if (down) v = std::trunc(slots_[ev.low] - 0.5);
        if (up) v = std::trunc(slots_[ev.high] + 0.5);
        modBounds(v, slots_[ev.low], slots_[ev.high]);
        break;
      case EventKind::Floor:
        if (down) v -= 1.0;
        if (up) v += 1.0;
        break;
      case EventKind::Sign:
        v = first > 0 ? 1.0 : -1.0;
        break;
      case EventKind::Less:
        v = first < 0 ? 1.0 : 0.0;
        break;
      case EventKind::Greater:
        v = first > 0 ? 1.0 : 0.0;
        break;
    }
    changed = changed || v != before;
  }
  if (!changed) return RootResponse::kContinue;
  ++events_;
  return RootResponse::kReinitialise;
}

void ModelDae::channels(double t, std::span<const double> w, std::span<const double> wdot,
                        std::span<double> out) const {
  load(t, w, wdot);
  run(model_.data().channels, Tape::kChannels, out);
}

void ModelDae::outputs(double t, std::span<const double> w, std::span<const double> wdot,
                       std::span<double> out) const {
  load(t, w, wdot);
  run(model_.data().outputs, Tape::kOutputs, out);
}

std::size_t ModelDae::externalInputCount() const {
  return model_.data().externalNames.size();
}

const std::string& ModelDae::externalInputName(std::size_t i) const {
  return model_.data().externalNames.at(i);
}

void ModelDae::setExternalInput(std::size_t i, double value) {
  if (i >= externalInputCount()) throw std::out_of_range("no ipc input " + std::to_string(i));
  slots_[model_.data().externalBase + i] = value;
}

}  // namespace bondsim::dae
