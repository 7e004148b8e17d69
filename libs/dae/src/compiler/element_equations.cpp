#include "element_equations.h"

#include <bondsim/expr/operators.h>
#include <bondsim/expr/slot_map.h>
#include <bondsim/expr/substitute.h>
#include <bondsim/expr/tree_eval.h>

#include <cmath>

#include "../number_format.h"

namespace bondsim::dae::compiler {

using bondgraph::ElementKind;
using bondgraph::PortKind;
using expr::Expr;

std::string elementName(const std::string& port, int dimension, int i) {
  return dimension == 1 ? port : port + "." + std::to_string(i);
}

namespace {

Expr var(const std::string& name) {
  return Expr::variable(name);
}

// builds the equations of one component
class ElementBuilder {
 public:
  ElementBuilder(const ElementInstance& el, FlatSystem& sys) : el_(el), sys_(sys) {
    // signal inputs are visible by port name (element names for vector ports)
    for (const auto& port : el.ports) {
      if (port.kind != PortKind::SignalIn) continue;
      const auto& names = el.signals.at(port.name);
      for (int i = 0; i < port.dimension; ++i) {
        inputs_.emplace(elementName(port.name, port.dimension, i), var(names[i]));
      }
    }
  }

  void build();

 private:
  void buildEquations();
  const BondEnd& bond(const std::string& port) const { return el_.bonds.at(port).at(0); }
  Expr effort(const std::string& port) const { return var(bond(port).effort); }
  Expr flow(const std::string& port) const { return var(bond(port).flow); }
  const std::string* text(const std::string& property) const {
    return el_.component->property(property);
  }
  std::string required(const std::string& property) const {
    const std::string* value = text(property);
    if (value == nullptr) fail(el_.origin, "missing property '" + property + "'");
    return *value;
  }
  Expr relation(const std::string& body, const std::string& property,
                std::map<std::string, Expr> locals = {}) const {
    locals.insert(inputs_.begin(), inputs_.end());
    return resolveExpression(body, property, locals, *el_.scope, el_.origin);
  }
  double constant(const std::string& property, double fallback) const {
    const std::string* value = text(property);
    if (value == nullptr) return fallback;
    const Expr e = relation(*value, property);
    for (const auto& v : expr::freeVariables(e)) {
      if (isLiveSlot(v))
        fail(el_.origin, "property '" + property +
                             "' needs a number fixed before the run, so "
                             "parameter '" +
                             v.substr(4) + "' cannot be live");
    }
    if (!expr::freeVariables(e).empty())
      fail(el_.origin, "property '" + property + "' must be constant");
    return expr::evaluateTree(e, expr::SlotMap(), {});
  }
  // a state's own tolerance (rtol, atol): a positive constant, or 0 for the run's
  double tolerance(const std::string& property) const {
    if (text(property) == nullptr) return 0.0;
    const double value = constant(property, 0.0);
    if (!(value > 0.0) || !std::isfinite(value))
      fail(el_.origin, "property '" + property + "' is " + detail::formatNumber(value) +
                           ": a tolerance must be positive and finite");
    return value;
  }
  void equation(const Expr& residual, const std::string& what) {
    sys_.addEquation(residual, el_.path, what, false, el_.origin);
  }
  // state x with rate z: x' - z = 0; returns z
  Expr state(const std::string& local, double initial) {
    const std::string name = el_.path + "." + local;
    if (!sys_.unknownIndex.count(name)) sys_.addUnknown(name, el_.path);
    sys_.makeState(name, initial);
    FlatUnknown& unknown = sys_.unknowns.at(sys_.unknownIndex.at(name));
    unknown.relativeTolerance = tolerance("rtol");
    unknown.absoluteTolerance = tolerance("atol");
    sys_.names.insert_or_assign(name, var(name));
    const Expr rate = sys_.addUnknown("d(" + name + ")/dt", el_.path);
    sys_.addEquation(var(derivativeName(name)) - rate, el_.path, "rate of " + local, true,
                     el_.origin);
    return rate;
  }
  std::vector<std::string> signalsOf(PortKind kind) const {
    std::vector<std::string> out;
    for (const auto& port : el_.ports) {
      if (port.kind != kind) continue;
      for (const auto& name : el_.signals.at(port.name)) out.push_back(name);
    }
    return out;
  }
  std::string name(const std::string& local) const { return el_.path + "." + local; }
  void junction(bool zero);
  void function();
  void summator();
  void startGuesses();
  std::string startVariable(const std::string& local) const;

  const ElementInstance& el_;
  FlatSystem& sys_;
  std::map<std::string, Expr> inputs_;
};

void ElementBuilder::junction(bool zero) {
  // the common variable, each bond's copy of it, the signed sum of the other one
  const std::string common = name(zero ? "e" : "f");
  const Expr c = sys_.addUnknown(common, el_.path);
  sys_.names.insert_or_assign(common, c);
  Expr sum = Expr::constant(0.0);
  for (const auto& port : el_.ports) {
    if (port.kind != PortKind::Power) continue;
    const auto& ends = el_.bonds.at(port.name);
    for (int i = 0; i < port.dimension; ++i) {
      const BondEnd& b = ends[i];
      const std::string label = "port " + elementName(port.name, port.dimension, i);
      equation(var(zero ? b.effort : b.flow) - c, (zero ? "effort of " : "flow of ") + label);
      const Expr other = var(zero ? b.flow : b.effort);
      sum = b.sign > 0 ? sum + other : sum - other;
    }
  }
  equation(sum, zero ? "sum of flows" : "sum of efforts");
  for (const auto& out : signalsOf(PortKind::SignalOut)) equation(var(out) - c, "signal " + out);
}

void ElementBuilder::function() {
  for (const auto& port : el_.ports) {
    if (port.kind != PortKind::SignalOut) continue;
    const auto& names = el_.signals.at(port.name);
    for (int i = 0; i < port.dimension; ++i) {
      const std::string property = elementName(port.name, port.dimension, i);
      const std::string* body = text(property);
      // a single output may also use the kind's "y" property
      if (body == nullptr && port.dimension == 1) body = text("y");
      if (body == nullptr) fail(el_.origin, "missing property '" + property + "'");
      equation(var(names[i]) - relation(*body, property), "output " + property);
    }
  }
}

void ElementBuilder::summator() {
  const auto in = signalsOf(PortKind::SignalIn);
  const std::string signs = text("signs") ? *text("signs") : std::string(in.size(), '+');
  if (signs.size() != in.size()) {
    fail(el_.origin, "property 'signs': " + std::to_string(signs.size()) + " signs for " +
                         std::to_string(in.size()) + " inputs");
  }
  Expr sum = Expr::constant(0.0);
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (signs[i] != '+' && signs[i] != '-') {
      fail(el_.origin, "property 'signs': '" + std::string(1, signs[i]) + "' is not + or -");
    }
    sum = signs[i] == '+' ? sum + var(in[i]) : sum - var(in[i]);
  }
  for (const auto& out : signalsOf(PortKind::SignalOut)) equation(var(out) - sum, "sum");
}

std::string ElementBuilder::startVariable(const std::string& local) const {
  const auto kind = el_.component->kind;
  if (kind == ElementKind::ZeroJunction || kind == ElementKind::OneJunction) return name(local);
  if ((local == "e" || local == "f") && el_.bonds.count("p"))
    return local == "e" ? bond("p").effort : bond("p").flow;
  if (local.size() == 2 && (local[0] == 'e' || local[0] == 'f') && el_.bonds.count(local.substr(1)))
    return local[0] == 'e' ? bond(local.substr(1)).effort : bond(local.substr(1)).flow;
  if (auto s = el_.signals.find(local); s != el_.signals.end() && !s->second.empty())
    return s->second[0];
  return name(local);
}

void ElementBuilder::startGuesses() {
  static const std::string kSuffix = "_start";
  for (const auto& property : el_.component->properties) {
    const std::string& key = property.name;
    if (key.size() <= kSuffix.size() ||
        key.compare(key.size() - kSuffix.size(), kSuffix.size(), kSuffix) != 0)
      continue;
    const std::string local = key.substr(0, key.size() - kSuffix.size());
    const std::string variable = startVariable(local);
    const auto index = sys_.unknownIndex.find(variable);
    if (index == sys_.unknownIndex.end())
      fail(el_.origin, "property '" + key + "': there is no unknown '" + local + "' to guess");
    FlatUnknown& unknown = sys_.unknowns.at(index->second);
    if (unknown.differential) {
      fail(el_.origin, "property '" + key + "': '" + local +
                           "' is a state; its initial value is the element's q0, p0 or y0");
    }
    unknown.initial = constant(key, 0.0);
    unknown.guessed = true;
  }
}

void ElementBuilder::build() {
  buildEquations();
  startGuesses();
}

void ElementBuilder::buildEquations() {
  const auto kind = el_.component->kind;
  switch (kind) {
    case ElementKind::SE:
      equation(effort("p") - relation(required("e"), "e"), "effort source");
      break;
    case ElementKind::SF:
      equation(flow("p") - relation(required("f"), "f"), "flow source");
      break;
    case ElementKind::C: {
      const Expr rate = state("q", constant("q0", 0.0));
      equation(rate - flow("p"), "flow into q");
      equation(effort("p") - relation(required("e"), "e", {{"q", var(name("q"))}}), "effort of q");
      break;
    }
    case ElementKind::I: {
      const Expr rate = state("p", constant("p0", 0.0));
      equation(rate - effort("p"), "effort on p");
      equation(flow("p") - relation(required("f"), "f", {{"p", var(name("p"))}}), "flow of p");
      break;
    }
    case ElementKind::R:
      if (text("e") != nullptr) {
        equation(effort("p") - relation(*text("e"), "e", {{"f", flow("p")}}), "resistance");
      } else {
        equation(flow("p") - relation(required("f"), "f", {{"e", effort("p")}}), "conductance");
      }
      break;
    case ElementKind::TF: {
      const Expr m = relation(required("m"), "m");
      // a flow ratio of its own breaks e1 f1 = e2 f2: energy accounting names such a TF
      const Expr mFlow = text("m_flow") != nullptr ? relation(*text("m_flow"), "m_flow") : m;
      equation(effort("1") - m * effort("2"), "effort ratio");
      equation(flow("2") - mFlow * flow("1"), "flow ratio");
      break;
    }
    case ElementKind::GY: {
      const Expr r = relation(required("r"), "r");
      equation(effort("1") - r * flow("2"), "effort of port 1");
      equation(effort("2") - r * flow("1"), "effort of port 2");
      break;
    }
    case ElementKind::ZeroJunction:
    case ElementKind::OneJunction:
      junction(kind == ElementKind::ZeroJunction);
      break;
    case ElementKind::Input:
      equation(var(el_.signals.at("y")[0]) - relation(required("y"), "y"), "input");
      break;
    case ElementKind::Function:
      function();
      break;
    case ElementKind::Integrator: {
      // the output signal itself is the state
      const Expr rate = state("y", constant("y0", 0.0));
      equation(rate - var(el_.signals.at("u")[0]), "integrand");
      if (const std::string* control = text("error-control")) {
        if (*control != "on" && *control != "off")
          fail(el_.origin, "property 'error-control' is '" + *control + "': write on or off");
        sys_.unknowns.at(sys_.unknownIndex.at(el_.signals.at("y")[0])).errorControlled =
            *control == "on";
      }
      break;
    }
    case ElementKind::Differentiator: {
      // y = du/dt, resolved symbolically once u is known in time and states (index reduction)
      const std::string u = el_.signals.at("u")[0];
      sys_.derivatives.push_back({"ddt:" + u, u, el_.path});
      equation(var(el_.signals.at("y")[0]) - var("ddt:" + u), "derivative");
      break;
    }
    case ElementKind::Summator:
      summator();
      break;
    case ElementKind::Gain:
      equation(
          var(el_.signals.at("y")[0]) - relation(required("k"), "k") * var(el_.signals.at("u")[0]),
          "gain");
      break;
    case ElementKind::Node: {
      const auto in = signalsOf(PortKind::SignalIn);
      if (in.size() != 1)
        fail(el_.origin, "a node needs exactly one input, not " + std::to_string(in.size()));
      for (const auto& out : signalsOf(PortKind::SignalOut))
        equation(var(out) - var(in[0]), "copy");
      break;
    }
    case ElementKind::Ipc:
      // outputs hold the viewer's reply, an external slot
      for (const auto& out : signalsOf(PortKind::SignalOut)) {
        const std::string slot = "ipc:" + out;
        sys_.externals.push_back(slot);
        equation(var(out) - var(slot), "viewer reply");
      }
      break;
    case ElementKind::XTPlot:
    case ElementKind::XYPlot:
    case ElementKind::Word:
      break;
  }
}

}  // namespace

void addElementEquations(const ElementInstance& element, FlatSystem& system) {
  ElementBuilder(element, system).build();
}

}  // namespace bondsim::dae::compiler
