#include <algorithm>

#include "bondsim/bondgraph/end_point_text.h"
#include "document_check.h"
#include "element_readers.h"
#include "name_index.h"

namespace bondsim::bondgraph::detail {

namespace {

std::string describe(const PortSpec& s) {
  std::string text =
      s.kind == PortKind::Power
          ? std::string("power ") + (s.direction == PowerDirection::In ? "in" : "out")
          : std::string(toString(s.kind));
  return text + " of dimension " + std::to_string(s.dimension);
}

bool sameSpec(const PortSpec& a, const PortSpec& b) {
  return a.name == b.name && a.kind == b.kind && a.direction == b.direction &&
         a.dimension == b.dimension;
}

EndPoint readEnd(const XmlSource& source, pugi::xml_node node, const char* attribute) {
  const std::string text = source.required(node, attribute);
  const std::optional<EndPoint> end = parseEndPoint(text);
  if (!end) {
    source.fail(node,
                "bad end point '" + text + "': expected Comp.port, Comp.port[i], port or port[i]");
  }
  return *end;
}

Connection readConnection(const XmlSource& source, pugi::xml_node node) {
  source.allowOnly(node, {"from", "to"});
  Connection c;
  c.line = source.line(node);
  c.from = readEnd(source, node, "from");
  c.to = readEnd(source, node, "to");
  for (pugi::xml_node point : source.children(node, {{"point", Repeat::Many}})) {
    source.allowOnly(point, {"x", "y"});
    source.children(point, {});
    c.route.push_back({source.requiredNumber(point, "x"), source.requiredNumber(point, "y")});
  }
  return c;
}

// the document ports mirror the owner's ports one for one
void checkMirror(const XmlSource& source, const PortOwner& owner, const Document& document,
                 const std::vector<pugi::xml_node>& portNodes) {
  for (std::size_t i = 0; i < document.ports.size(); ++i) {
    const PortSpec& inner = document.ports[i].port.spec;
    const auto outer = std::find_if(owner.ports->begin(), owner.ports->end(),
                                    [&](const Port& p) { return p.spec.name == inner.name; });
    if (outer == owner.ports->end()) {
      source.fail(portNodes[i],
                  "document port '" + inner.name + "' is not a port of " + owner.description);
    }
    if (!sameSpec(outer->spec, inner)) {
      source.fail(portNodes[i], "document port '" + inner.name + "' is " + describe(inner) +
                                    " but the port of " + owner.description + " is " +
                                    describe(outer->spec));
    }
  }
  for (const Port& outer : *owner.ports) {
    const bool mirrored =
        std::any_of(document.ports.begin(), document.ports.end(),
                    [&](const DocumentPort& p) { return p.port.spec.name == outer.spec.name; });
    if (!mirrored) {
      source.fail(owner.node, "port '" + outer.spec.name + "' of " + owner.description +
                                  " has no document port inside");
    }
  }
}

}  // namespace

Document readDocument(const XmlSource& source, pugi::xml_node node, const PortOwner& owner) {
  source.allowOnly(node, {});
  Document document;
  std::vector<pugi::xml_node> parameters, ports, components;
  for (pugi::xml_node child : source.children(node, {{"parameter", Repeat::Many},
                                                     {"port", Repeat::Many},
                                                     {"component", Repeat::Many},
                                                     {"bond", Repeat::Many},
                                                     {"signal", Repeat::Many}})) {
    const std::string tag = child.name();
    if (tag == "parameter") parameters.push_back(child);
    if (tag == "port") ports.push_back(child);
    if (tag == "component") components.push_back(child);
    if (tag == "bond") document.bonds.push_back(readConnection(source, child));
    if (tag == "signal") document.signals.push_back(readConnection(source, child));
  }
  if (owner.ports == nullptr && !parameters.empty()) {
    source.fail(parameters.front(),
                "parameters of the top document are written in <bondgraph>, before <document>");
  }
  if (owner.ports == nullptr && !ports.empty()) {
    source.fail(ports.front(), "the top document has no ports");
  }
  document.parameters = readParameters(source, parameters);
  for (pugi::xml_node p : ports) {
    DocumentPort port;
    port.port = readPort(source, p, &port.position);
    document.ports.push_back(std::move(port));
  }
  std::vector<Port> plain;
  for (const DocumentPort& p : document.ports) plain.push_back(p.port);
  checkUniquePorts(source, ports, plain);
  if (owner.ports != nullptr) checkMirror(source, owner, document, ports);
  NameIndex componentNames;
  for (pugi::xml_node c : components) {
    Component component = readComponent(source, c, owner.depth);
    if (const auto first = componentNames.add(component.name, component.line)) {
      source.fail(c, "duplicate component name '" + component.name + "' (first on line " +
                         std::to_string(*first) + ")");
    }
    document.components.push_back(std::move(component));
  }
  checkConnections(document, source.file(), ownPorts);
  return document;
}

}  // namespace bondsim::bondgraph::detail
