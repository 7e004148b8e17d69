#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "bondsim/dae/compiled_model.h"
#include "bondsim/dae/dae_system.h"

namespace bondsim::expr {
class Program;
}

namespace bondsim::dae::compiler {
struct SwitchSample;
}

namespace bondsim::dae::detail {
class TimeSignals;
}

namespace bondsim::dae {

/// The runtime half of a CompiledModel: a DaeSystem holding the discrete states of the events
/// (mod sectors, held branches) and the ipc inputs. One per run; the model must outlive it.
class ModelDae : public DaeSystem {
 public:
  /// Runtime data for `model`, discrete states at their start values.
  explicit ModelDae(const CompiledModel& model);
  ~ModelDae() override;
  ModelDae(const ModelDae&) = delete;
  ModelDae& operator=(const ModelDae&) = delete;
  /// Number of unknowns N.
  std::size_t size() const override;
  /// The first stateCount() unknowns are differential.
  std::vector<bool> differentialMask() const override;
  /// Output-only states whose rate jumps are not error-controlled.
  std::vector<bool> errorControlMask() const override;
  std::vector<UnknownTolerance> unknownTolerances() const override;
  /// Integrators with error-control off that nothing else uses.
  std::size_t quadratureCount() const override;
  /// Their start values.
  void initialQuadratures(std::span<double> q) const override;
  /// Their rates at (t, w, w').
  void quadratureRates(double t, std::span<const double> w, std::span<const double> wdot,
                       std::span<double> rates) const override;
  /// The unknowns their rates read.
  std::vector<std::size_t> quadratureInputs() const override;
  /// Their values, seen by channels() and outputs().
  void setQuadratures(std::span<const double> q) override;
  /// Clears the event counter (the held values are set by initialValues).
  void resetDiscreteState() override;
  /// States at their initial values, algebraic unknowns solved by Newton where the algebraic
  /// block is regular, every mode settled from those values (right limits at the start time).
  void initialValues(std::span<double> w, std::span<double> wdot) const override;
  /// The compiled residual tape.
  void residual(double t, std::span<const double> w, std::span<const double> wdot,
                std::span<double> r) const override;
  /// Always true: the Jacobian is compiled symbolically.
  bool hasAnalyticJacobian() const override { return true; }
  /// The model's fixed union pattern.
  const SparsePattern& jacobianPattern() const override;
  /// The compiled dF/dw + cj dF/dw' tape, pattern order.
  void jacobian(double t, std::span<const double> w, std::span<const double> wdot, double cj,
                std::span<double> values) const override;
  /// Hierarchical name of unknown i.
  std::string unknownName(std::size_t i) const override;
  /// "Component: what" of equation i.
  std::string equationName(std::size_t i) const override;
  /// Hierarchical name of the integrator state of quadrature i.
  std::string quadratureName(std::size_t i) const override;
  /// Root functions of the events (2 per mod / floor, 1 per comparison, sign, abs, min, max).
  std::size_t rootCount() const override;
  /// The compiled root tape.
  void roots(double t, std::span<const double> w, std::span<const double> wdot,
             std::span<double> g) const override;
  /// Switches the sectors whose roots fired, then settles the sign and relation modes by event
  /// iteration; kReinitialise if anything changed. Throws std::runtime_error naming the
  /// relation and its component when a mode chatters.
  RootResponse onRoot(double t, std::span<const int> found, std::span<double> w,
                      std::span<double> wdot) override;
  /// True if a held sign or relation mode differs from its right limit at (t, w, w').
  bool eventDue(double t, std::span<const double> w, std::span<const double> wdot) const override;
  /// True once after setExternalInput or setLiveParameter changed a value.
  bool takeInputChange() override;

  /// Display channel values (channelNames order) at (t, w, w').
  void channels(double t, std::span<const double> w, std::span<const double> wdot,
                std::span<double> out) const;
  /// Named output values (outputNames order) at (t, w, w').
  void outputs(double t, std::span<const double> w, std::span<const double> wdot,
               std::span<double> out) const;
  /// Energy column values (ModelInfo::energy order) at (t, w, w') [W or J].
  void energy(double t, std::span<const double> w, std::span<const double> wdot,
              std::span<double> out) const;
  /// Number of ipc output signals (values from the viewer).
  std::size_t externalInputCount() const;
  /// Name of ipc output signal i, e.g. "Pipe.y".
  const std::string& externalInputName(std::size_t i) const;
  /// Sets ipc output signal i, held until changed; a change makes the solver restart there.
  void setExternalInput(std::size_t i, double value);
  /// Number of live parameters (CompileOptions::liveParameters).
  std::size_t liveParameterCount() const;
  /// Hierarchical name of live parameter i, e.g. "Chassis.m".
  const std::string& liveParameterName(std::size_t i) const;
  /// Index of the live parameter named `name`; throws std::out_of_range naming it if none.
  std::size_t liveParameterIndex(const std::string& name) const;
  /// The value live parameter i holds now (its model value until set) [its units].
  double liveParameter(std::size_t i) const;
  /// Sets live parameter i, held until changed. Called from the row callback, a change takes
  /// effect from that output time on: the solver restarts there with consistent values
  /// (takeInputChange). Throws std::invalid_argument naming it for a non-finite value.
  void setLiveParameter(std::size_t i, double value);
  /// The start time initialValues() evaluates at (default 0) [s].
  void setStartTime(double t0);
  /// Roots handled so far (onRoot calls that changed a discrete state).
  long eventCount() const { return events_; }

 private:
  enum class Tape {
    kResidual,
    kJacobian,
    kRoots,
    kArguments,
    kStart,
    kChannels,
    kOutputs,
    kQuadratures,
    kEnergy,
    kCount
  };
  void run(const expr::Program& program, Tape tape, std::span<double> out) const;
  void load(double t, std::span<const double> w, std::span<const double> wdot,
            bool withSignals = true) const;
  void sample(double t, std::span<const double> w, std::span<const double> wdot,
              compiler::SwitchSample& s) const;
  bool settleModes(double t, std::span<double> w, std::span<double> wdot, bool start,
                   const std::vector<bool>& fired) const;
  std::string describeEvent(std::size_t k) const;
  void withCurrentModes(const std::function<bool()>& evaluate) const;

  const CompiledModel& model_;
  mutable std::vector<double> slots_;
  mutable std::vector<double> scratch_;
  mutable std::array<std::vector<double>, static_cast<std::size_t>(Tape::kCount)> workspaces_;
  double startTime_ = 0.0;
  long events_ = 0;
  int burst_ = 0;                  // events at one instant in a row
  double lastEventTime_ = -1e300;  // [s]
  bool inputChanged_ = false;
  std::unique_ptr<detail::TimeSignals> signals_;  // integrators of time alone (null: none)
};

}  // namespace bondsim::dae
