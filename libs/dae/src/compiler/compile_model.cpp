// the compiler pipeline: flatten, lower events, check structure, eliminate, compile tapes
#include <bondsim/expr/derivative.h>
#include <bondsim/expr/jacobian.h>
#include <bondsim/expr/operators.h>
#include <bondsim/expr/parser.h>
#include <bondsim/expr/printer.h>
#include <bondsim/expr/simplify.h>
#include <bondsim/expr/substitute.h>
#include <bondsim/expr/tree_eval.h>

#include <algorithm>
#include <map>
#include <set>

#include "bond_causality.h"
#include "bondsim/dae/compiled_model.h"
#include "compile_steps.h"
#include "compiled_data.h"
#include "energy_account.h"
#include "error_control.h"
#include "flattener.h"
#include "index_reduction.h"
#include "output_partition.h"
#include "pass_log.h"
#include "quadrature_selection.h"
#include "trivial_elimination.h"

namespace bondsim::dae {

using compiler::CompiledData;
using compiler::FlatSystem;
using expr::Expr;

CompiledModel compileModel(const bondgraph::Model& model, const CompileOptions& options) {
  compiler::PassLog log;
  FlatSystem sys = compiler::flatten(model, options);
  const std::vector<Expr> outputs = compiler::resolveOutputs(model, sys);
  log.mark("flatten");
  // discontinuities become held discrete states
  compiler::EventLowering lowering;
  for (auto& eq : sys.equations) eq.residual = lowering.lower(eq.residual, eq.component);
  log.mark("lower events");
  // the full flat system must be structurally regular
  {
    std::vector<Expr> residuals;
    std::vector<std::string> eqNames, unknownNames;
    std::vector<compiler::Origin> origins;
    for (const auto& eq : sys.equations) {
      residuals.push_back(eq.residual);
      eqNames.push_back(eq.component + ": " + eq.what);
      origins.push_back(eq.origin);
    }
    for (const auto& u : sys.unknowns) unknownNames.push_back(u.name);
    compiler::checkStructure(compiler::incidence(residuals, eqNames, unknownNames), model, origins);
  }
  log.mark("check structure");
  // which end of each bond imposes its effort, on the system as flattened (causal strokes)
  const compiler::CausalStructure causalStructure = compiler::captureCausalStructure(sys);
  log.mark("match causality");
  compiler::ReducedSystem reduced =
      compiler::eliminateTrivialEquations(sys, options.eliminateTrivialEquations);
  const expr::Substitution derivatives = compiler::resolveDerivatives(sys, model);
  compiler::carryStartGuesses(sys, reduced);
  // without elimination the unknowns it would remove start from the values it would give them
  if (!options.eliminateTrivialEquations) {
    compiler::guessFromElimination(sys, compiler::eliminateTrivialEquations(sys, true),
                                   lowering.events());
  }
  log.mark("eliminate trivial equations");
  const auto reduce = [&](const Expr& e) {
    const Expr r =
        reduced.eliminated.empty() ? e : expr::simplify(expr::substitute(e, reduced.eliminated));
    return derivatives.empty() ? r : expr::simplify(expr::substitute(r, derivatives));
  };

  // the residuals IDA would see, and the same with every event resolved to its direct value
  std::vector<Expr> lowered, direct;
  std::vector<std::string> names;
  std::size_t states = 0;
  for (const Expr& r : reduced.residuals) lowered.push_back(reduce(r));
  const expr::Substitution directEvents = compiler::directValues(lowering.events(), reduce);
  const auto unlower = [&](const Expr& e) {
    return directEvents.empty() ? e : expr::simplify(expr::substitute(e, directEvents));
  };
  for (std::size_t j : reduced.unknowns) {
    names.push_back(sys.unknowns[j].name);
    if (sys.unknowns[j].differential) ++states;
  }
  const std::size_t flatStates = states, flatEquations = sys.equations.size();
  std::vector<StateInfo> modelStates;  // every state, those index reduction demotes included
  for (std::size_t p = 0; p < states; ++p) {
    const auto& u = sys.unknowns[reduced.unknowns[p]];
    modelStates.push_back({u.name, u.component, u.initial});
  }
  log.mark("substitute eliminated");
  // storage in derivative causality: differentiate the hidden constraints (index 2 to 1)
  const compiler::IndexReduction indexReduction =
      compiler::reduceIndex(sys, reduced, lowered, names, states, unlower, options.reduceIndex);
  log.mark("reduce index");
  for (const Expr& r : lowered) direct.push_back(unlower(r));
  // what only feeds outputs leaves the simultaneous solve
  const compiler::OutputPartition part =
      compiler::partitionOutputs(names, states, direct, lowered, options.partitionOutputs);
  log.mark("partition outputs");
  const auto explicitValue = [&](const Expr& e) {
    return part.explicitValues.empty() ? e
                                       : expr::simplify(expr::substitute(e, part.explicitValues));
  };

  // output-only states with error-control off, each rate free of the others: quadratures
  compiler::QuadratureCandidates quadrature;  // state -> (rate eq, rate)
  for (std::size_t i = 0; i < states; ++i) {
    if (!part.outputState[i]) continue;
    const std::size_t p = part.stateOfRate[i];
    if (sys.unknowns[reduced.unknowns[p]].errorControlled) continue;
    const auto rate =
        compiler::explicitRate(explicitValue(direct[i]), compiler::derivativeName(names[p]));
    if (rate) quadrature.emplace(p, std::make_pair(i, *rate));
  }
  compiler::dropQuadraturesReadingOthers(quadrature, names);
  if (reduced.unknowns.size() - part.explicitCount == quadrature.size()) quadrature.clear();

  // integrators whose rate reads time alone are known functions of t: integrated apart, to near
  // rounding, and read by the equations like inputs (a reference heading, a ramp's integral)
  struct TimeAlone {
    std::size_t row;  // its rate equation
    Expr rate, held;  // its rate, and the same with held modes
  };
  std::map<std::size_t, TimeAlone> signals;  // by state
  {
    std::map<std::string, std::size_t, std::less<>> stateOfDerivative;
    for (std::size_t p = 0; p < states; ++p) {
      stateOfDerivative.emplace(compiler::derivativeName(names[p]), p);
    }
    for (std::size_t i = 0; i < states && i < reduced.residuals.size(); ++i) {
      if (!part.keptEquation[i]) continue;
      const Expr r = explicitValue(direct[i]);
      if ((r.op() != expr::Op::Add && r.op() != expr::Op::Sub) || !r.arg(0).isVariable()) continue;
      const auto it = stateOfDerivative.find(r.arg(0).name());
      if (it == stateOfDerivative.end()) continue;
      const std::size_t p = it->second;
      if (quadrature.count(p) || !sys.unknowns[reduced.unknowns[p]].errorControlled) continue;
      if (i < part.outputState.size() && part.outputState[i] && part.stateOfRate[i] != p) continue;
      const auto rate = compiler::explicitRate(r, it->first);
      const Expr heldRow = part.outputState[i]
                               ? expr::simplify(expr::substitute(lowered[i], part.explicitLowered))
                               : lowered[i];
      const auto held = compiler::explicitRate(heldRow, it->first);
      if (!rate || !held || !compiler::readsTimeAlone(*rate)) continue;
      signals.emplace(p, TimeAlone{i, *rate, *held});
    }
  }
  if (reduced.unknowns.size() - part.explicitCount - quadrature.size() == signals.size()) {
    signals.clear();  // IDA needs an unknown
  }
  std::set<std::size_t> signalRows;      // their rate equations
  expr::Substitution signalDerivatives;  // x' -> its rate with held modes, for the other rows
  for (const auto& [p, signal] : signals) {
    signalRows.insert(signal.row);
    signalDerivatives.emplace(compiler::derivativeName(names[p]), signal.held);
  }
  const auto withSignalRates = [&](const Expr& e) {
    return signalDerivatives.empty() ? e : expr::simplify(expr::substitute(e, signalDerivatives));
  };
  log.mark("select quadratures and time signals");

  auto data = std::make_shared<CompiledData>();
  CompiledData& d = *data;
  std::vector<Expr> residuals, quadratureRates, signalRates;
  std::vector<compiler::Origin> keptOrigins;
  std::map<std::size_t, std::size_t> position;  // reduced unknown -> index in w
  for (std::size_t p = 0; p < reduced.unknowns.size(); ++p) {
    if (part.explicitValues.count(names[p])) continue;
    const auto& u = sys.unknowns[reduced.unknowns[p]];
    if (auto sig = signals.find(p); sig != signals.end()) {
      d.signalNames.push_back(u.name);
      d.signalInitial.push_back(u.initial);
      signalRates.push_back(sig->second.rate);
      continue;
    }
    if (auto q = quadrature.find(p); q != quadrature.end()) {
      d.quadratureNames.push_back(u.name);
      d.quadratureInitial.push_back(u.initial);
      quadratureRates.push_back(q->second.second);
      continue;
    }
    position.emplace(p, d.unknownNames.size());
    d.unknownNames.push_back(u.name);
    d.unknownComponents.push_back(u.component);
    d.initial.push_back(u.initial);  // a state's start value, an algebraic unknown's guess
    d.tolerances.push_back({u.relativeTolerance, u.absoluteTolerance});
    if (u.differential) ++d.states;
  }
  d.errorControlled.assign(d.unknownNames.size(), true);
  for (std::size_t i = 0; i < reduced.equations.size(); ++i) {
    if (!part.keptEquation[i]) continue;
    const bool output = i < states && part.outputState[i];
    if (output && quadrature.count(part.stateOfRate[i])) continue;
    if (signalRows.count(i)) continue;
    const auto& eq = sys.equations[reduced.equations[i]];
    d.equationNames.push_back(eq.component + ": " + eq.what);
    keptOrigins.push_back(eq.origin);
    // an output-only state marked error-control="off" needs no events: its rate is direct
    const bool untested =
        output && !sys.unknowns[reduced.unknowns[part.stateOfRate[i]]].errorControlled;
    if (untested) {
      residuals.push_back(withSignalRates(explicitValue(direct[i])));
      d.errorControlled[position.at(part.stateOfRate[i])] = false;
    } else if (output) {
      residuals.push_back(
          withSignalRates(expr::simplify(expr::substitute(lowered[i], part.explicitLowered))));
    } else {
      residuals.push_back(withSignalRates(lowered[i]));
    }
  }
  d.n = d.unknownNames.size();
  log.mark("assemble IDA system");
  // an algebraic unknown whose value has a kink or an unbounded slope in time (abs, sqrt, a mode
  // switched by the unknowns, and every alias of one) leaves IDA's local error test: its accuracy
  // is its arguments', and at a root its own derivatives are unbounded (an orifice flow
  // Cv sqrt|dp| as the flow reverses)
  std::set<std::string> switchedSlots;
  for (const auto& ev : lowering.events()) {
    bool readsUnknowns = false;
    for (const Expr& arg : {reduce(ev.a), reduce(ev.b)}) {
      for (const auto& v : expr::freeVariables(arg)) readsUnknowns = readsUnknowns || v != "t";
    }
    if (readsUnknowns) switchedSlots.insert(ev.value);
  }
  // IDA's polynomial does not follow an untested unknown: outputs read it through its row
  const compiler::UntestedAlgebraics untested =
      compiler::untestedAlgebraics(residuals, d.states, d.unknownNames, switchedSlots);
  const expr::Substitution& untestedValues = untested.values;
  for (std::size_t i = d.states; i < d.n; ++i) {
    if (untested.marked[i]) d.errorControlled[i] = false;
  }
  compiler::checkStructure(compiler::incidence(residuals, d.equationNames, d.unknownNames), model,
                           keptOrigins);
  log.mark("error control and structure");

  // slots: w, w', t, cj, discrete, ipc
  expr::SlotMap slots;
  for (const auto& name : d.unknownNames) slots.add(name);
  for (const auto& name : d.unknownNames) slots.add(compiler::derivativeName(name));
  d.timeSlot = slots.add("t");
  d.cjSlot = slots.add("cj");
  d.discreteBase = slots.size();
  for (const auto& s : lowering.slots()) slots.add(s);
  d.discreteCount = lowering.slots().size();
  d.externalBase = slots.size();
  for (const auto& s : sys.externals) slots.add(s);
  d.externalNames = sys.externals;
  d.liveBase = slots.size();
  for (const auto& name : sys.liveParameters) {
    slots.add(compiler::liveSlotName(name));
    d.liveNames.push_back(name);
    for (const auto& p : sys.parameters) {
      if (p.name == name) d.liveInitial.push_back(p.value);
    }
  }
  // energy accounting (docs/energy.md): its integrals join the quadratures, 0 at the start
  const compiler::EnergyAccount energy =
      options.energy ? compiler::energyAccount(sys) : compiler::EnergyAccount{};
  const std::size_t modelQuadratures = d.quadratureNames.size();
  for (const auto& q : energy.quadratureNames) {
    d.quadratureNames.push_back(q);
    d.quadratureInitial.push_back(0.0);
  }
  d.quadratureBase = slots.size();
  for (const auto& q : d.quadratureNames) slots.add(q);
  d.signalBase = slots.size();
  for (const auto& x : d.signalNames) slots.add(x);
  d.slotCount = slots.size();
  {
    expr::SlotMap timeAlone;
    timeAlone.add("t");
    d.signalRates = expr::compile(signalRates, timeAlone);
  }

  d.residual = expr::compile(residuals, slots);
  log.mark("compile residual tapes");
  compiler::compileJacobian(d, residuals, slots);
  log.mark("compile Jacobian");

  // events still used by the residuals: root functions and their arguments
  // a jump in an integrator's rate of time alone is a kink in what reads it: still an event
  std::vector<Expr> usingEvents = residuals;
  for (const auto& [p, signal] : signals) usingEvents.push_back(signal.held);
  const std::vector<bool> used = compiler::eventsUsedBy(lowering.events(), usingEvents, reduce);
  std::vector<Expr> roots, arguments;
  for (std::size_t k = 0; k < lowering.events().size(); ++k) {
    if (!used[k]) continue;
    const auto& ev = lowering.events()[k];
    d.events.push_back({ev.kind, slots.at(ev.value), ev.low.empty() ? 0 : slots.at(ev.low),
                        ev.high.empty() ? 0 : slots.at(ev.high),
                        ev.band.empty() ? 0 : slots.at(ev.band), roots.size(), ev.roots,
                        arguments.size(), ev.text, ev.component});
    for (std::size_t r = 0; r < ev.roots; ++r) {
      roots.push_back(withSignalRates(reduce(lowering.roots()[ev.firstRoot + r])));
    }
    arguments.push_back(withSignalRates(reduce(ev.a)));
    arguments.push_back(withSignalRates(reduce(ev.b)));
  }
  // abs stays exact; its kinks in F are roots at which the solver restarts
  for (const Expr& x : compiler::absArguments(residuals)) {
    d.events.push_back({compiler::EventKind::Kink, 0, 0, 0, 0, roots.size(), 1, arguments.size(),
                        "abs(" + expr::toString(x) + ")", ""});
    roots.push_back(x);
    arguments.push_back(x);
    arguments.push_back(Expr::constant(0.0));
  }
  d.roots = expr::compile(roots, slots);
  d.arguments = expr::compile(arguments, slots);
  // a changed ipc value must restart the solver where F or an event reads it
  {
    std::set<std::string> read;
    for (const auto* list : {&residuals, &roots, &arguments}) {
      for (const Expr& e : *list) {
        for (auto& v : expr::freeVariables(e)) read.insert(std::move(v));
      }
    }
    for (const auto& name : sys.externals) d.externalRestarts.push_back(read.count(name) > 0);
  }
  log.mark("compile events");

  // states fixed by an algebraic equation alone (e.g. a differentiator's helper)
  std::vector<Expr> starts;
  for (std::size_t i = d.states; i < d.n; ++i) {
    const Expr& r = residuals[i];
    std::vector<std::size_t> mentioned;
    for (const auto& v : expr::freeVariables(r)) {
      if (auto s = slots.find(v); s && *s < d.n) mentioned.push_back(*s);
    }
    if (mentioned.size() != 1 || mentioned[0] >= d.states) continue;
    const std::string& x = d.unknownNames[mentioned[0]];
    const Expr c = expr::differentiate(r, x);
    if (!expr::freeVariables(c).empty() || c.isConstant(0.0)) continue;
    starts.push_back(expr::simplify(Expr::variable(x) - r / c));
    d.startTargets.push_back(mentioned[0]);
  }
  d.startValues = expr::compile(starts, slots);

  // channels and outputs see the modes the integration holds; an operation that the solved
  // equations do not hold is evaluated directly
  expr::Substitution unheld;
  {
    std::vector<Expr> seen;
    for (const auto& c : sys.channels) seen.push_back(lowering.lower(c.value, c.shortName));
    for (const Expr& e : outputs) seen.push_back(lowering.lower(e));
    const expr::Substitution all = compiler::directValues(lowering.events(), reduce);
    for (std::size_t k = 0; k < lowering.events().size(); ++k) {
      if (k < used.size() && used[k]) continue;
      const auto& ev = lowering.events()[k];
      unheld.emplace(ev.value, all.at(ev.value));
    }
  }
  const auto heldValue = [&](const Expr& e) {
    Expr lowered =
        part.explicitLowered.empty()
            ? reduce(lowering.lower(e))
            : expr::simplify(expr::substitute(reduce(lowering.lower(e)), part.explicitLowered));
    if (!untestedValues.empty())
      lowered = expr::simplify(expr::substitute(lowered, untestedValues));
    lowered = withSignalRates(lowered);
    return unheld.empty() ? lowered : expr::simplify(expr::substitute(lowered, unheld));
  };
  std::vector<Expr> channelValues, outputValues;
  for (const auto& c : sys.channels) {
    d.channelNames.push_back(c.shortName);
    channelValues.push_back(heldValue(c.value));
  }
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    d.outputNames.push_back(model.outputs[i].name);
    outputValues.push_back(heldValue(outputs[i]));
  }
  d.channels = expr::compile(channelValues, slots);
  d.outputs = expr::compile(outputValues, slots);
  // the energy rates and columns read the unknowns as the outputs do
  std::vector<Expr> energyValues;
  for (const Expr& rate : energy.rates) quadratureRates.push_back(heldValue(rate));
  for (const Expr& value : energy.values) energyValues.push_back(heldValue(value));
  d.energy = expr::compile(energyValues, slots);
  d.quadratureRates = expr::compile(quadratureRates, slots);
  {
    std::set<std::size_t> read;
    for (const Expr& rate : quadratureRates) {
      for (const auto& v : expr::freeVariables(rate)) {
        if (auto slot = slots.find(v); slot && *slot < 2 * d.n) read.insert(*slot % d.n);
      }
    }
    d.quadratureInputs.assign(read.begin(), read.end());
    for (const Expr& rate : quadratureRates) {
      for (const auto& x : d.signalNames) {
        d.quadraturesReadSignals = d.quadraturesReadSignals || expr::dependsOn(rate, x);
      }
    }
  }
  log.mark("compile starts and outputs");

  // info
  ModelInfo& info = d.info;
  info.differentialEquations = d.states;  // IDA's; the quadratures are counted apart
  info.algebraicEquations = d.n - d.states;
  info.equationsBeforeElimination = sys.equations.size();
  info.eliminatedVariables = reduced.eliminated.size();
  info.jacobianNonZeros = d.pattern.nonZeros();
  info.eventFunctions = roots.size();
  info.explicitEquations = part.explicitCount;
  info.quadratures = modelQuadratures;  // the energy integrals are counted apart
  info.uncontrolledStates = info.quadratures;
  info.timeSignals = d.signalNames.size();
  for (std::size_t i = 0; i < d.n; ++i) {
    if (d.errorControlled[i]) continue;
    ++(i < d.states ? info.uncontrolledStates : info.untestedAlgebraics);
  }
  info.sizeReport = std::to_string(d.states) + " differential + " + std::to_string(d.n - d.states) +
                    " algebraic equations";
  info.flatSizeReport = std::to_string(flatStates) + " differential + " +
                        std::to_string(flatEquations - flatStates) + " algebraic equations";
  info.structuralIndex = indexReduction.index;
  info.differentiatedEquations = indexReduction.differentiated;
  info.dummyDerivatives = indexReduction.dummyStates;
  info.derivativeCausality = indexReduction.dummyComponents;
  // every state of the model, quadratures included, in model order
  info.states = std::move(modelStates);
  for (std::size_t p = 0; p < reduced.unknowns.size(); ++p) {
    const auto& u = sys.unknowns[reduced.unknowns[p]];
    if (u.guessed && position.count(p))
      info.startGuesses.push_back({u.name, u.component, u.initial});
  }
  info.channels = d.channelNames;
  info.outputs = d.outputNames;
  info.parameters = sys.parameters;
  info.liveParameters = d.liveNames;
  info.energy = energy.columns;
  info.causality = compiler::assignCausality(causalStructure, sys.bonds, indexReduction.dummyStates,
                                             indexReduction.dummyComponents);
  info.algebraicLoops = compiler::findAlgebraicLoops(causalStructure, indexReduction.dummyStates);
  log.mark("assign causality");
  info.passes = log.passes();
  return CompiledModel(std::move(data));
}

}  // namespace bondsim::dae
