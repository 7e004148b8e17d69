#include "bondsim/dae/model_dae.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>

#include "../number_format.h"
#include "../time_signals.h"
#include "algebraic_start.h"
#include "compiled_data.h"
#include "event_modes.h"

namespace bondsim::dae {

using compiler::EventKind;

namespace {

// sector bounds of mod's k (C fmod: k = trunc(a/b), so k = 0 spans (-1, 1))
void modBounds(double k, double& low, double& high) {
  low = k > 0 ? k : (k < 0 ? k - 1.0 : -1.0);
  high = k > 0 ? k + 1.0 : (k < 0 ? k : 1.0);
}

constexpr int kMaxEventsAtOneInstant = 100;

bool allFinite(std::span<const double> values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

}  // namespace

ModelDae::ModelDae(const CompiledModel& model)
    : model_(model), slots_(model.data().slotCount, 0.0) {
  std::copy(model.data().liveInitial.begin(), model.data().liveInitial.end(),
            slots_.begin() + static_cast<long>(model.data().liveBase));
  scratch_.resize(std::max({model.data().arguments.outputCount(),
                            model.data().startValues.outputCount(), std::size_t{1}}));
  const auto& d = model.data();
  if (!d.signalNames.empty()) {
    auto rates = [&d, ws = d.signalRates.makeWorkspace()](double t, std::span<double> out) mutable {
      const double time[] = {t};
      d.signalRates.evaluate(time, out, ws);
    };
    signals_ = std::make_unique<detail::TimeSignals>(
        d.signalInitial, std::move(rates), [&d](std::size_t i) { return d.signalNames.at(i); });
  }
}

ModelDae::~ModelDae() = default;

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

std::vector<UnknownTolerance> ModelDae::unknownTolerances() const {
  const auto& own = model_.data().tolerances;
  const bool any = std::any_of(own.begin(), own.end(), [](const UnknownTolerance& u) {
    return u.relative > 0.0 || u.absolute > 0.0;
  });
  return any ? own : std::vector<UnknownTolerance>{};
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
  load(t, w, wdot, model_.data().quadraturesReadSignals);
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
  burst_ = 0;
  lastEventTime_ = -std::numeric_limits<double>::infinity();
  inputChanged_ = false;
  // modes start undecided (0) and get their values in initialValues
  const auto& d = model_.data();
  std::fill(slots_.begin() + static_cast<long>(d.discreteBase),
            slots_.begin() + static_cast<long>(d.discreteBase + d.discreteCount), 0.0);
}

void ModelDae::setStartTime(double t0) {
  startTime_ = t0;
}

void ModelDae::run(const expr::Program& program, Tape tape, std::span<double> out) const {
  auto& ws = workspaces_[static_cast<std::size_t>(tape)];
  if (ws.empty()) ws = program.makeWorkspace();
  program.evaluate(slots_, out, ws);
}

void ModelDae::load(double t, std::span<const double> w, std::span<const double> wdot,
                    bool withSignals) const {
  const auto& d = model_.data();
  std::copy(w.begin(), w.end(), slots_.begin());
  std::copy(wdot.begin(), wdot.end(), slots_.begin() + static_cast<long>(d.n));
  slots_[d.timeSlot] = t;
  if (signals_ && withSignals) {
    signals_->valuesAt(t, std::span<double>(slots_.data() + d.signalBase, signals_->size()));
  }
}

void ModelDae::sample(double t, std::span<const double> w, std::span<const double> wdot,
                      compiler::SwitchSample& s) const {
  const auto& d = model_.data();
  const std::size_t m = d.arguments.outputCount();
  const std::span<double> out(scratch_.data(), m);
  s.a.assign(d.events.size(), 0.0);
  s.b.assign(d.events.size(), 0.0);
  s.aDot.assign(d.events.size(), 0.0);
  s.bDot.assign(d.events.size(), 0.0);
  load(t, w, wdot);
  run(d.arguments, Tape::kArguments, out);
  for (std::size_t k = 0; k < d.events.size(); ++k) {
    s.a[k] = out[d.events[k].argument];
    s.b[k] = out[d.events[k].argument + 1];
  }
  // rates along (w, w') by central differences in time
  const double step = 1e-7 * std::max(1.0, std::abs(t));
  std::vector<double> moved(w.begin(), w.end());
  for (const double sense : {1.0, -1.0}) {
    for (std::size_t i = 0; i < w.size(); ++i) moved[i] = w[i] + sense * step * wdot[i];
    load(t + sense * step, moved, wdot);
    run(d.arguments, Tape::kArguments, out);
    for (std::size_t k = 0; k < d.events.size(); ++k) {
      s.aDot[k] += sense * out[d.events[k].argument] / (2.0 * step);
      s.bDot[k] += sense * out[d.events[k].argument + 1] / (2.0 * step);
    }
  }
}

std::string ModelDae::describeEvent(std::size_t k) const {
  const auto& ev = model_.data().events[k];
  return "'" + ev.text + "'" + (ev.component.empty() ? "" : " of component '" + ev.component + "'");
}

bool ModelDae::settleModes(double t, std::span<double> w, std::span<double> wdot, bool start,
                           const std::vector<bool>& fired) const {
  const auto& d = model_.data();
  constexpr int kMaxIterations = 32;
  bool changedAny = false;
  std::vector<bool> triedZero(d.events.size(), false);
  std::vector<std::vector<double>> history;
  const auto modes = [&] {
    std::vector<double> v;
    for (const auto& ev : d.events) v.push_back(slots_[ev.value]);
    return v;
  };
  history.push_back(modes());
  compiler::SwitchSample s;
  for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
    // consistent algebraic values and rates for the modes held now (kept as they are when the
    // algebraic block is not regular)
    compiler::solveAlgebraicStart(*this, t, d.states, w, wdot);
    sample(t, w, wdot, s);
    bool changed = false;
    for (std::size_t k = 0; k < d.events.size(); ++k) {
      const auto& ev = d.events[k];
      double& v = slots_[ev.value];
      const double before = v;
      if (!compiler::isSwitchKind(ev.kind)) {
        if (!start || ev.kind == EventKind::Kink) continue;
        v = compiler::rightLimitSector(ev, s.a[k], s.b[k], s.aDot[k], s.bDot[k]);
        if (ev.kind == EventKind::Mod) modBounds(v, slots_[ev.low], slots_[ev.high]);
        changed = changed || v != before;
        continue;
      }
      double& band = slots_[ev.band];
      bool sticks = false;
      // a root IDA found on interpolated values may leave consistent values a little off zero:
      // it is on the boundary within the interpolation's accuracy
      const double reach =
          fired.empty() || !fired[k] ? band : std::max(band, compiler::rootReach(s.a[k], s.b[k]));
      v = compiler::rightLimitMode(ev, s.a[k], s.b[k], s.aDot[k], s.bDot[k], reach, sticks);
      const double newBand = sticks ? compiler::stickingBand(s.a[k], s.b[k]) : 0.0;
      if (v != before || (newBand == 0.0) != (band == 0.0)) changed = true;
      band = newBand;
    }
    if (!changed) return changedAny;
    changedAny = true;
    std::vector<double> now = modes();
    if (std::find(history.begin(), history.end(), now) == history.end()) {
      history.push_back(std::move(now));
      continue;
    }
    // a cycle: a sign that flips both ways may stay at zero; anything else chatters
    bool resolved = false;
    std::string chattering;
    for (std::size_t k = 0; k < d.events.size(); ++k) {
      const auto& ev = d.events[k];
      if (history.back()[k] == now[k] && history.size() > 1 &&
          history[history.size() - 2][k] == now[k])
        continue;
      if (ev.kind == EventKind::Sign && !triedZero[k]) {
        triedZero[k] = true;
        slots_[ev.value] = 0.0;
        resolved = true;
      } else if (chattering.empty()) {
        chattering = describeEvent(k);
      }
    }
    if (!resolved) {
      throw std::runtime_error("the mode of " + chattering +
                               " chatters: neither branch is consistent with the motion it gives"
                               " (a sliding mode the model does not describe)");
    }
    history.push_back(modes());
  }
  throw std::runtime_error("event iteration did not settle within " +
                           std::to_string(kMaxIterations) + " rounds");
}

void ModelDae::initialValues(std::span<double> w, std::span<double> wdot) const {
  const auto& d = model_.data();
  std::copy(d.initial.begin(), d.initial.end(), w.begin());
  std::fill(wdot.begin(), wdot.end(), 0.0);
  std::copy(d.quadratureInitial.begin(), d.quadratureInitial.end(),
            slots_.begin() + static_cast<long>(d.quadratureBase));
  slots_[d.timeSlot] = startTime_;
  if (signals_) signals_->reset(startTime_);
  // states pinned by an algebraic equation start on it; then the discrete states
  for (int pass = 0; pass < 2; ++pass) {
    load(startTime_, w, wdot);
    run(d.startValues, Tape::kStart,
        std::span<double>(scratch_.data(), d.startValues.outputCount()));
    for (std::size_t i = 0; i < d.startTargets.size(); ++i) w[d.startTargets[i]] = scratch_[i];
  }
  // consistent algebraic values, with every mode chosen from them (right limits at t0)
  const auto& events = d.events;
  for (const auto& ev : events) {
    if (ev.kind == EventKind::Mod) modBounds(slots_[ev.value], slots_[ev.low], slots_[ev.high]);
  }
  if (events.empty()) {
    compiler::solveAlgebraicStart(*this, startTime_, d.states, w, wdot);
  } else {
    settleModes(startTime_, w, wdot, true, {});
  }
}

void ModelDae::residual(double t, std::span<const double> w, std::span<const double> wdot,
                        std::span<double> r) const {
  load(t, w, wdot);
  run(model_.data().residual, Tape::kResidual, r);
  if (!allFinite(r))
    withCurrentModes([&] {
      run(model_.data().residual, Tape::kResidual, r);
      return allFinite(r);
    });
}

void ModelDae::withCurrentModes(const std::function<bool()>& evaluate) const {
  // a step past a root still holds the old mode, whose branch may be out of its domain there
  // (sqrt of a negative): evaluate with the modes the values have now; the root restarts later.
  // First only the modes clearly past their boundary; if that is not enough, also those within
  // the boundary's tolerance on its other side (a root located a little early or late)
  const auto& d = model_.data();
  const std::span<double> args(scratch_.data(), d.arguments.outputCount());
  run(d.arguments, Tape::kArguments, args);
  std::vector<std::pair<std::size_t, double>> held;
  const auto restore = [&] {
    for (auto it = held.rbegin(); it != held.rend(); ++it) slots_[it->first] = it->second;
    held.clear();
  };
  for (const bool nearBoundary : {false, true}) {
    for (const auto& ev : d.events) {
      if (!compiler::isSwitchKind(ev.kind)) continue;
      const double a = args[ev.argument];
      const double b = args[ev.argument + 1];
      const double g = ev.kind == EventKind::Sign ? a : a - b;
      const double tolerance = nearBoundary
                                   ? slots_[ev.band]
                                   : std::max(slots_[ev.band], compiler::boundaryTolerance(a, b));
      if (std::abs(g) <= tolerance || g == 0.0) continue;
      const double mode = compiler::switchMode(ev.kind, g);
      if (mode == slots_[ev.value]) continue;
      held.emplace_back(ev.value, slots_[ev.value]);
      slots_[ev.value] = mode;
    }
    if (held.empty()) continue;
    const bool finite = evaluate();
    restore();
    if (finite) return;
  }
}

const SparsePattern& ModelDae::jacobianPattern() const {
  return model_.data().pattern;
}

void ModelDae::jacobian(double t, std::span<const double> w, std::span<const double> wdot,
                        double cj, std::span<double> values) const {
  load(t, w, wdot);
  slots_[model_.data().cjSlot] = cj;
  run(model_.data().jacobian, Tape::kJacobian, values);
  if (!allFinite(values))
    withCurrentModes([&] {
      run(model_.data().jacobian, Tape::kJacobian, values);
      return allFinite(values);
    });
  // an unbounded slope where the residual is finite (sqrt at 0: 1/(2 sqrt 0), or 0 * inf):
  // the iteration matrix only steers Newton, so such an entry is left out (0)
  if (!allFinite(values)) {
    std::vector<double> r(model_.data().n);
    residual(t, w, wdot, r);
    if (allFinite(r)) {
      for (double& v : values) {
        if (!std::isfinite(v)) v = 0.0;
      }
    }
  }
}

std::string ModelDae::unknownName(std::size_t i) const {
  return model_.unknownName(i);
}
std::string ModelDae::equationName(std::size_t i) const {
  return model_.equationName(i);
}
std::string ModelDae::quadratureName(std::size_t i) const {
  return model_.data().quadratureNames.at(i);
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
  bool switches = false;
  for (const auto& ev : d.events) {
    if (compiler::isSwitchKind(ev.kind)) {
      switches = true;
      continue;
    }
    const int first = found[ev.firstRoot];
    const int second = ev.roots > 1 ? found[ev.firstRoot + 1] : 0;
    if (first == 0 && second == 0) continue;
    if (ev.kind == EventKind::Kink) {
      changed = true;  // nothing held: restart the BDF history at the kink
      continue;
    }
    double& v = slots_[ev.value];
    const double before = v;
    // a sector is left downward through its lower root, upward through its upper one; a root
    // in the other direction is the boundary just crossed (ignored)
    const double direction =
        ev.kind == EventKind::Mod && scratch_[ev.argument + 1] < 0 ? -1.0 : 1.0;
    const bool down = first != 0 && first * direction < 0;
    const bool up = second != 0 && second * direction > 0;
    if (ev.kind == EventKind::Mod) {
      if (down) v = std::trunc(slots_[ev.low] - 0.5);
      if (up) v = std::trunc(slots_[ev.high] + 0.5);
      modBounds(v, slots_[ev.low], slots_[ev.high]);
    } else {
      if (down) v -= 1.0;
      if (up) v += 1.0;
    }
    changed = changed || v != before;
  }
  // sign and relations: event iteration from the values at t, right limits on the boundary
  if (switches) {
    std::vector<bool> fired(d.events.size(), false);
    for (std::size_t k = 0; k < d.events.size(); ++k) {
      const auto& ev = d.events[k];
      for (std::size_t r = 0; r < ev.roots; ++r)
        fired[k] = fired[k] || found[ev.firstRoot + r] != 0;
    }
    changed = settleModes(t, w, wdot, false, fired) || changed;
  }
  if (!changed) return RootResponse::kContinue;
  ++events_;
  // many events at one instant: chattering
  if (t - lastEventTime_ <= 1e-9 * std::max(1.0, std::abs(t))) {
    if (++burst_ > kMaxEventsAtOneInstant) {
      throw std::runtime_error(std::to_string(burst_) + " events within " +
                               detail::formatNumber(1e-9 * std::max(1.0, std::abs(t))) +
                               " s at t = " + detail::formatNumber(t) + " s: the model chatters");
    }
  } else {
    burst_ = 0;
  }
  lastEventTime_ = t;
  return RootResponse::kReinitialise;
}

bool ModelDae::eventDue(double t, std::span<const double> w, std::span<const double> wdot) const {
  const auto& d = model_.data();
  bool any = false;
  for (const auto& ev : d.events) any = any || compiler::isSwitchKind(ev.kind);
  if (!any) return false;
  compiler::SwitchSample s;
  sample(t, w, wdot, s);
  for (std::size_t k = 0; k < d.events.size(); ++k) {
    const auto& ev = d.events[k];
    if (!compiler::isSwitchKind(ev.kind)) continue;
    bool sticks = false;
    const double mode =
        compiler::rightLimitMode(ev, s.a[k], s.b[k], s.aDot[k], s.bDot[k], slots_[ev.band], sticks);
    if (mode != slots_[ev.value]) return true;
  }
  return false;
}

bool ModelDae::takeInputChange() {
  const bool changed = inputChanged_;
  inputChanged_ = false;
  return changed;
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

void ModelDae::energy(double t, std::span<const double> w, std::span<const double> wdot,
                      std::span<double> out) const {
  load(t, w, wdot);
  run(model_.data().energy, Tape::kEnergy, out);
}

std::size_t ModelDae::externalInputCount() const {
  return model_.data().externalNames.size();
}

const std::string& ModelDae::externalInputName(std::size_t i) const {
  return model_.data().externalNames.at(i);
}

void ModelDae::setExternalInput(std::size_t i, double value) {
  if (i >= externalInputCount()) throw std::out_of_range("no ipc input " + std::to_string(i));
  double& slot = slots_[model_.data().externalBase + i];
  if (slot != value && model_.data().externalRestarts[i]) inputChanged_ = true;
  slot = value;
}

std::size_t ModelDae::liveParameterCount() const {
  return model_.data().liveNames.size();
}

const std::string& ModelDae::liveParameterName(std::size_t i) const {
  return model_.data().liveNames.at(i);
}

std::size_t ModelDae::liveParameterIndex(const std::string& name) const {
  const auto& names = model_.data().liveNames;
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) throw std::out_of_range("'" + name + "' is not a live parameter");
  return static_cast<std::size_t>(it - names.begin());
}

double ModelDae::liveParameter(std::size_t i) const {
  if (i >= liveParameterCount()) throw std::out_of_range("no live parameter " + std::to_string(i));
  return slots_[model_.data().liveBase + i];
}

void ModelDae::setLiveParameter(std::size_t i, double value) {
  if (i >= liveParameterCount()) throw std::out_of_range("no live parameter " + std::to_string(i));
  if (!std::isfinite(value)) {
    throw std::invalid_argument("live parameter '" + liveParameterName(i) + "' cannot be set to " +
                                detail::formatNumber(value));
  }
  double& slot = slots_[model_.data().liveBase + i];
  if (slot != value) inputChanged_ = true;
  slot = value;
}

}  // namespace bondsim::dae
