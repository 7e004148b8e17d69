#include <algorithm>
#include <optional>

#include <stdexcept>

#include "bondsim/bondgraph/end_point_text.h"
#include "bondsim/bondgraph/trace_colour.h"
#include "element_readers.h"

namespace bondsim::bondgraph::detail {

namespace {

// why a kind cannot have a port of this kind, or nullopt when it can
std::optional<std::string> portKindProblem(ElementKind kind, PortKind port) {
  const std::string name(kindName(kind));
  switch (kind) {
    case ElementKind::ZeroJunction:
    case ElementKind::OneJunction:
      if (port == PortKind::SignalIn)
        return "a '" + name + "' junction has power ports and signal outputs only";
      return std::nullopt;
    case ElementKind::XTPlot:
    case ElementKind::XYPlot:
      if (port != PortKind::SignalIn) return "a '" + name + "' display has signal inputs only";
      return std::nullopt;
    case ElementKind::Word:
      return std::nullopt;
    default:
      if (port == PortKind::Power) return "a '" + name + "' block has signal ports only";
      return std::nullopt;
  }
}

// the properties a component may have: a function has one per output port
std::vector<std::string> allowedProperties(const Component& c) {
  std::vector<std::string> names;
  if (c.kind != ElementKind::Function) {
    names = propertyNames(c.kind);
    for (auto& s : startPropertyNames(c.kind)) names.push_back(std::move(s));
    return names;
  }
  for (const Port& p : c.ports) {
    if (p.spec.kind == PortKind::SignalOut) names.push_back(p.spec.name);
  }
  for (const Port& p : c.ports) {
    if (p.spec.kind == PortKind::SignalOut) names.push_back(p.spec.name + "_start");
  }
  return names;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "'" : ", '") + n + "'";
  return out.empty() ? "none" : out;
}

void readPorts(const XmlSource& source, const std::vector<pugi::xml_node>& nodes, Component& c) {
  for (pugi::xml_node node : nodes) {
    // kinds with fixed ports may add signal inputs (modulation), bond-graph elements only
    const bool modulation = !hasDeclaredPorts(c.kind) && isBondGraphElement(c.kind) &&
                            std::string(node.attribute("kind").as_string()) == "in";
    if (!hasDeclaredPorts(c.kind) && !modulation) {
      source.fail(node, "a '" + std::string(kindName(c.kind)) +
                            "' has fixed ports and may declare only signal inputs (component '" +
                            c.name + "')");
    }
    Port port = readPort(source, node, nullptr);
    if (hasDeclaredPorts(c.kind)) {
      if (auto problem = portKindProblem(c.kind, port.spec.kind)) source.fail(node, *problem);
    }
    if (modulation) {
      for (const PortSpec& fixed : fixedPorts(c.kind)) {
        if (fixed.name == port.spec.name) {
          source.fail(node, "signal input '" + port.spec.name +
                                "' is named like the fixed port of a '" +
                                std::string(kindName(c.kind)) + "'");
        }
      }
    }
    c.ports.push_back(std::move(port));
  }
  checkUniquePorts(source, nodes, c.ports);
}

void checkSigns(const XmlSource& source, pugi::xml_node node, const Component& c,
                const std::string& signs) {
  if (signs.find_first_not_of("+-") != std::string::npos) {
    source.fail(node, "signs may hold only '+' and '-', not '" + signs + "'");
  }
  int inputs = 0;
  for (const Port& p : c.ports) {
    if (p.spec.kind == PortKind::SignalIn) inputs += p.spec.dimension;
  }
  if (static_cast<int>(signs.size()) != inputs) {
    source.fail(node, "signs '" + signs + "' has " + std::to_string(signs.size()) +
                          " signs but the summator has " + std::to_string(inputs) + " inputs");
  }
}

// the ipc block's trace colour channel, reported at the property its message names first
void checkTraceColour(const XmlSource& source, const std::vector<pugi::xml_node>& nodes,
                      const Component& c) {
  try {
    (void)traceColourOf(c);
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();  // "property 'NAME' ..."
    const std::size_t open = what.find('\'');
    const std::string name = what.substr(open + 1, what.find('\'', open + 1) - open - 1);
    for (pugi::xml_node node : nodes) {
      if (node.attribute("name").as_string() == name) source.fail(node, what);
    }
  }
}

void readProperties(const XmlSource& source, const std::vector<pugi::xml_node>& nodes,
                    Component& c) {
  const std::vector<std::string> allowed = allowedProperties(c);
  for (pugi::xml_node node : nodes) {
    source.allowOnly(node, {"name", "value"});
    Property property{source.required(node, "name"), source.required(node, "value")};
    if (std::find(allowed.begin(), allowed.end(), property.name) == allowed.end()) {
      source.fail(node, "a '" + std::string(kindName(c.kind)) + "' has no property '" +
                            property.name + "' (it has " + joined(allowed) + ")");
    }
    if (c.property(property.name) != nullptr) {
      source.fail(node, "duplicate property '" + property.name + "'");
    }
    if (property.name == "signs") {
      checkSigns(source, node, c, property.value);
    } else if (property.name == "error-control") {
      if (property.value != "on" && property.value != "off")
        source.fail(node, "property 'error-control' is '" + property.value + "': write on or off");
    } else if (!isTextProperty(property.name)) {
      checkExpression(source, node, property.value);
    }
    c.properties.push_back(std::move(property));
  }
  if (c.kind == ElementKind::R && c.property("e") != nullptr && c.property("f") != nullptr) {
    source.fail(nodes.back(), "an 'R' takes 'e' or 'f', not both");
  }
  if (c.kind == ElementKind::Ipc) checkTraceColour(source, nodes, c);
}

}  // namespace

Component readComponent(const XmlSource& source, pugi::xml_node node, int depth) {
  source.allowOnly(node, {"name", "kind", "x", "y", "rotation", "flip", "ref"});
  Component c;
  c.line = source.line(node);
  c.name = source.required(node, "name");
  if (!isIdentifier(c.name))
    source.fail(node, "component name '" + c.name + "' is not an identifier");
  const std::string kind = source.required(node, "kind");
  const std::optional<ElementKind> parsed = kindFromName(kind);
  if (!parsed) source.fail(node, "unknown kind '" + kind + "'");
  c.kind = *parsed;
  c.placement.position = {source.number(node, "x", 0.0), source.number(node, "y", 0.0)};
  c.placement.rotation = source.integer(node, "rotation", 0);
  if (c.placement.rotation % 90 != 0 || c.placement.rotation < 0 || c.placement.rotation > 270) {
    source.fail(node,
                "rotation must be 0, 90, 180 or 270, not " + std::to_string(c.placement.rotation));
  }
  c.placement.flipped = source.boolean(node, "flip", false);
  c.reference = source.optional(node, "ref").value_or("");
  if (node.attribute("ref") && c.kind != ElementKind::Word) {
    source.fail(node, "only a word model may have 'ref'");
  }
  if (node.attribute("ref") && !isIdentifier(c.reference)) {
    source.fail(node, "library name '" + c.reference + "' is not an identifier");
  }
  std::vector<pugi::xml_node> ports, properties, parameters;
  pugi::xml_node document;
  for (pugi::xml_node child : source.children(node, {{"port", Repeat::Many},
                                                     {"property", Repeat::Many},
                                                     {"parameter", Repeat::Many},
                                                     {"document", Repeat::Once}})) {
    const std::string tag = child.name();
    if (tag == "port") ports.push_back(child);
    if (tag == "property") properties.push_back(child);
    if (tag == "parameter") parameters.push_back(child);
    if (tag == "document") document = child;
  }
  readPorts(source, ports, c);
  readProperties(source, properties, c);
  c.parameters = readParameters(source, parameters);
  if (document && c.kind != ElementKind::Word) {
    source.fail(document, "only a word model has a <document> (component '" + c.name + "')");
  }
  if (c.kind == ElementKind::Word) {
    if (document && !c.reference.empty()) {
      source.fail(node, "a word model has either 'ref' or an inline <document>, not both");
    }
    if (!document && c.reference.empty()) {
      source.fail(node, "a word model needs 'ref' or an inline <document>");
    }
  }
  if (document) {
    if (depth + 1 > kMaxDocumentDepth) {
      source.fail(document, "word models are nested more than " +
                                std::to_string(kMaxDocumentDepth) + " levels deep");
    }
    const PortOwner owner{&c.ports, node, "word model '" + c.name + "'", depth + 1};
    c.document = std::make_unique<Document>(readDocument(source, document, owner));
  }
  return c;
}

}  // namespace bondsim::bondgraph::detail
