#include "document_check.h"

#include <algorithm>
#include <string_view>
#include <unordered_map>

#include "bondsim/bondgraph/connection_rules.h"
#include "bondsim/bondgraph/end_point_text.h"
#include "bondsim/bondgraph/model_error.h"

namespace bondsim::bondgraph::detail {

namespace {

// one end resolved to the port spec it has as seen from inside the document
struct ResolvedEnd {
  PortSpec spec;              // dimension 1 when an element is picked; reversed for document ports
  bool documentPort = false;  // the end is a port of the document itself
};

const char* directionName(PowerDirection d) {
  return d == PowerDirection::In ? "in" : "out";
}

// the spec of a word model's port as seen from inside its document
PortSpec reversed(PortSpec spec) {
  if (spec.kind == PortKind::Power) {
    spec.direction =
        spec.direction == PowerDirection::In ? PowerDirection::Out : PowerDirection::In;
  } else {
    spec.kind = spec.kind == PortKind::SignalIn ? PortKind::SignalOut : PortKind::SignalIn;
  }
  return spec;
}

std::string listNames(const std::vector<PortSpec>& ports) {
  std::string out;
  for (const PortSpec& p : ports) out += (out.empty() ? "" : ", ") + p.name;
  return out.empty() ? "none" : out;
}

class Checker {
 public:
  Checker(const Document& document, const std::string& file, const PortResolver& resolve)
      : document_(document), file_(file), resolve_(resolve) {
    // the first component of each name, as Document::component finds it
    for (const Component& c : document.components) components_.try_emplace(c.name, &c);
  }

  void check(const Connection& c, bool isBond) const {
    const std::string label = connectionLabel(c, isBond);
    const auto fail = [&](const std::string& message) {
      throw ModelError(file_, c.line, label, message);
    };
    if (c.from == c.to) fail("a connection cannot join an end point to itself");
    const std::optional<ResolvedEnd> from = resolve(c.from, fail);
    const std::optional<ResolvedEnd> to = resolve(c.to, fail);
    if (!from || !to) return;  // a library reference whose ports are not known yet
    const bool fromPower = from->spec.kind == PortKind::Power;
    const bool toPower = to->spec.kind == PortKind::Power;
    if (isBond && !fromPower && !toPower) {
      fail("'" + formatEndPoint(c.from) + "' and '" + formatEndPoint(c.to) +
           "' are signal ports: join them with <signal>, not <bond>");
    }
    if (!isBond && fromPower && toPower) {
      fail("'" + formatEndPoint(c.from) + "' and '" + formatEndPoint(c.to) +
           "' are power ports: join them with <bond>, not <signal>");
    }
    if (auto problem =
            connectionError({c.from.component, &from->spec}, {c.to.component, &to->spec})) {
      fail(*problem);
    }
    if (isBond &&
        (from->spec.direction != PowerDirection::Out || to->spec.direction != PowerDirection::In)) {
      fail("power directions clash: a bond runs from an 'out' port to an 'in' port, but '" +
           formatEndPoint(c.from) + "' is '" + directionName(from->spec.direction) + "'" +
           (from->documentPort ? " inside its document" : "") + " and '" + formatEndPoint(c.to) +
           "' is '" + directionName(to->spec.direction) + "'" +
           (to->documentPort ? " inside its document" : ""));
    }
  }

 private:
  template <typename Fail>
  std::optional<ResolvedEnd> resolve(const EndPoint& end, const Fail& fail) const {
    ResolvedEnd out;
    if (end.component.empty()) {
      const auto it =
          std::find_if(document_.ports.begin(), document_.ports.end(),
                       [&](const DocumentPort& p) { return p.port.spec.name == end.port; });
      if (it == document_.ports.end()) fail("this document has no port '" + end.port + "'");
      out.spec = reversed(it->port.spec);
      out.documentPort = true;
    } else {
      const auto found = components_.find(end.component);
      const Component* component = found == components_.end() ? nullptr : found->second;
      if (component == nullptr) fail("no component named '" + end.component + "' in this document");
      const std::optional<std::vector<PortSpec>> ports = resolve_(*component);
      if (!ports) return std::nullopt;
      const auto it = std::find_if(ports->begin(), ports->end(),
                                   [&](const PortSpec& p) { return p.name == end.port; });
      if (it == ports->end()) {
        fail("component '" + end.component + "' has no port '" + end.port +
             "' (its ports: " + listNames(*ports) + ")");
      }
      out.spec = *it;
    }
    if (end.index >= 0) {
      if (end.index >= out.spec.dimension) {
        fail("index " + std::to_string(end.index) + " is out of range: port '" +
             formatEndPoint({end.component, end.port, -1}) + "' has dimension " +
             std::to_string(out.spec.dimension) + " (indices 0 to " +
             std::to_string(out.spec.dimension - 1) + ")");
      }
      out.spec.dimension = 1;
      out.spec.name += "[" + std::to_string(end.index) + "]";
    }
    return out;
  }

  const Document& document_;
  const std::string& file_;
  const PortResolver& resolve_;
  std::unordered_map<std::string_view, const Component*> components_;
};

}  // namespace

std::optional<std::vector<PortSpec>> ownPorts(const Component& component) {
  if (!hasDeclaredPorts(component.kind)) {
    std::vector<PortSpec> fixed = fixedPorts(component.kind);
    for (const Port& p : component.ports) fixed.push_back(p.spec);
    return fixed;
  }
  if (component.kind == ElementKind::Word && !component.reference.empty() &&
      component.ports.empty()) {
    return std::nullopt;
  }
  std::vector<PortSpec> specs;
  for (const Port& p : component.ports) specs.push_back(p.spec);
  return specs;
}

void checkConnections(const Document& document, const std::string& file,
                      const PortResolver& resolve) {
  const Checker checker(document, file, resolve);
  for (const Connection& c : document.bonds) checker.check(c, true);
  for (const Connection& c : document.signals) checker.check(c, false);
}

std::string connectionLabel(const Connection& connection, bool isBond) {
  return std::string(isBond ? "<bond" : "<signal") + " from=\"" + formatEndPoint(connection.from) +
         "\" to=\"" + formatEndPoint(connection.to) + "\">";
}

}  // namespace bondsim::bondgraph::detail
