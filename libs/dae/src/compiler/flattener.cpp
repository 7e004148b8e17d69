#include "flattener.h"

#include <bondsim/bondgraph/connection_rules.h>
#include <bondsim/expr/expr.h>

#include <deque>
#include <set>

#include "element_equations.h"
#include "hierarchy_walk.h"

namespace bondsim::dae::compiler {

using bondgraph::ElementKind;
using bondgraph::PortKind;
using expr::Expr;

namespace {

bool isJunction(ElementKind k) {
  return k == ElementKind::ZeroJunction || k == ElementKind::OneJunction;
}

// the name an elementary terminal gives to a bond's effort ("e") or flow ("f")
std::string terminalVariable(const Terminal& t, const char* which) {
  const ElementKind k = t.owner->component->kind;
  if (k == ElementKind::TF || k == ElementKind::GY) return t.path + "." + which + t.port->name;
  if (isJunction(k)) {
    return t.path + "." + elementName(t.port->name, t.port->dimension, t.element) + "." + which;
  }
  return t.path + "." + which;
}

std::string terminalSignal(const Terminal& t) {
  return t.path + "." + elementName(t.port->name, t.port->dimension, t.element);
}

// follows a scalar bond or signal from elementary terminal `start` through word-model ports
struct Chain {
  int end = -1;
  std::vector<int> through;
  std::vector<bool> startOutside;  // per passed terminal: the start lies outside its word model
};

Chain follow(const Walk& walk, int start, std::vector<bool>& usedEdge) {
  Chain chain;
  int node = start;
  int edge = walk.terminals[start].outside[0];
  while (true) {
    usedEdge[edge] = true;
    const Edge& e = walk.edges[edge];
    const int next = e.from == node ? e.to : e.from;
    const Terminal& t = walk.terminals[next];
    if (t.owner != nullptr) {
      chain.end = next;
      return chain;
    }
    chain.through.push_back(next);
    const bool cameFromOutside = t.outside[0] == edge;
    chain.startOutside.push_back(cameFromOutside);
    edge = cameFromOutside ? t.inside[0] : t.outside[0];
    node = next;
  }
}

}  // namespace

FlatSystem flatten(const bondgraph::Model& model, const CompileOptions& options) {
  Walk walk = walkHierarchy(model, options);
  FlatSystem sys;
  std::vector<bool> usedEdge(walk.edges.size(), false);
  // every scalar bond / signal starts at an elementary terminal
  for (std::size_t i = 0; i < walk.terminals.size(); ++i) {
    const Terminal& t = walk.terminals[i];
    if (t.owner == nullptr || usedEdge[t.outside[0]]) continue;
    const Chain chain = follow(walk, static_cast<int>(i), usedEdge);
    const Terminal& u = walk.terminals[chain.end];
    const bool power = t.port->kind == PortKind::Power;
    const bool tIsSource = power ? t.port->direction == bondgraph::PowerDirection::Out
                                 : t.port->kind == PortKind::SignalOut;
    const Terminal& src = tIsSource ? t : u;
    const Terminal& dst = tIsSource ? u : t;
    if (power) {
      // named after the non-junction end, else the source end
      const Terminal& named =
          isJunction(src.owner->component->kind) && !isJunction(dst.owner->component->kind) ? dst
                                                                                            : src;
      const std::string e = terminalVariable(named, "e");
      const std::string f = terminalVariable(named, "f");
      const Expr ev = sys.addUnknown(e, named.path);
      const Expr fv = sys.addUnknown(f, named.path);
      for (const Terminal* end : {&src, &dst}) {
        sys.names.insert_or_assign(terminalVariable(*end, "e"), ev);
        sys.names.insert_or_assign(terminalVariable(*end, "f"), fv);
        const int sign = end->port->direction == bondgraph::PowerDirection::In ? 1 : -1;
        end->owner->bonds[end->port->name][end->element] = {e, f, sign};
      }
      FlatBond bond{e,
                    {src.path, src.port->name, src.element, src.owner->component->kind},
                    {dst.path, dst.port->name, dst.element, dst.owner->component->kind},
                    {},
                    {},
                    f};
      for (std::size_t k = 0; k < chain.through.size(); ++k) {
        const Terminal& p = walk.terminals[chain.through[k]];
        const std::string base =
            p.path + "." + elementName(p.port->name, p.port->dimension, p.element);
        sys.names.insert_or_assign(base + ".e", ev);
        sys.names.insert_or_assign(base + ".f", fv);
        bond.ports.push_back({p.path, p.port->name, p.element});
        // the chain was followed from t: the source end's side is t's when t is the source
        bond.fromOutside.push_back(tIsSource == chain.startOutside[k]);
      }
      sys.bonds.push_back(std::move(bond));
    } else {
      const std::string name = terminalSignal(src);
      const Expr v = sys.addUnknown(name, src.path);
      for (const Terminal* end : {&src, &dst}) {
        sys.names.insert_or_assign(terminalSignal(*end), v);
        end->owner->signals[end->port->name][end->element] = name;
      }
      for (int w : chain.through) sys.names.insert_or_assign(terminalSignal(walk.terminals[w]), v);
    }
  }
  // equations, display channels
  std::map<std::string, int> shortCount;
  for (ElementInstance& el : walk.elements) {
    addElementEquations(el, sys);
    const ElementKind k = el.component->kind;
    if (k != ElementKind::XTPlot && k != ElementKind::XYPlot && k != ElementKind::Ipc) continue;
    for (const auto& port : el.ports) {
      if (port.kind != PortKind::SignalIn) continue;
      for (int i = 0; i < port.dimension; ++i) {
        const std::string local = elementName(port.name, port.dimension, i);
        const std::string shortName = el.component->name + "." + local;
        sys.channels.push_back(
            {shortName, el.path + "." + local, Expr::variable(el.signals.at(port.name)[i])});
        ++shortCount[shortName];
      }
    }
  }
  for (FlatChannel& c : sys.channels) {
    if (shortCount[c.shortName] > 1) c.shortName = c.fullName;
  }
  for (const auto& scope : walk.scopes) scope.collect(sys.parameters);
  sys.liveParameters = options.liveParameters;
  return sys;
}

}  // namespace bondsim::dae::compiler
