#include "bondsim/bondgraph/connection_rules.h"

namespace bondsim::bondgraph {

std::optional<std::string> connectionError(const PortRef& from, const PortRef& to) {
  const PortSpec& a = *from.port;
  const PortSpec& b = *to.port;
  const std::string names = "'" + from.label() + "' and '" + to.label() + "'";
  // power joins power only
  if ((a.kind == PortKind::Power) != (b.kind == PortKind::Power)) {
    return "cannot connect " + std::string(toString(a.kind)) + " port '" + from.label() + "' to " +
           toString(b.kind) + " port '" + to.label() + "': bonds join power ports only";
  }
  // a signal line runs from an output to an input
  if (a.kind != PortKind::Power &&
      !(a.kind == PortKind::SignalOut && b.kind == PortKind::SignalIn)) {
    return "cannot connect " + std::string(toString(a.kind)) + " port '" + from.label() + "' to " +
           toString(b.kind) + " port '" + to.label() +
           "': a signal line runs from an output to an input";
  }
  if (a.dimension != b.dimension) {
    return "cannot connect " + names + ": '" + from.label() + "' carries " +
           std::to_string(a.dimension) + " and '" + to.label() + "' carries " +
           std::to_string(b.dimension) + (a.kind == PortKind::Power ? " bonds" : " signals");
  }
  return std::nullopt;
}

}  // namespace bondsim::bondgraph
