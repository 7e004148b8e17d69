#include <bondsim/expr/parser.h>

#include "bondsim/bondgraph/end_point_text.h"
#include "element_readers.h"
#include "name_index.h"

namespace bondsim::bondgraph::detail {

Port readPort(const XmlSource& source, pugi::xml_node node, Point* position) {
  if (position != nullptr) {
    source.allowOnly(node, {"name", "kind", "direction", "dimension", "side", "offset", "x", "y"});
  } else {
    source.allowOnly(node, {"name", "kind", "direction", "dimension", "side", "offset"});
  }
  Port port;
  port.spec.name = source.required(node, "name");
  if (!isPortName(port.spec.name)) {
    source.fail(node, "port name '" + port.spec.name + "' may hold only letters, digits and '_'");
  }
  const std::string kind = source.optional(node, "kind").value_or("power");
  if (kind == "power") {
    port.spec.kind = PortKind::Power;
    const std::string direction = source.required(node, "direction");
    if (direction != "in" && direction != "out") {
      source.fail(node, "direction must be 'in' or 'out', not '" + direction + "'");
    }
    port.spec.direction = direction == "in" ? PowerDirection::In : PowerDirection::Out;
  } else if (kind == "in" || kind == "out") {
    port.spec.kind = kind == "in" ? PortKind::SignalIn : PortKind::SignalOut;
    port.spec.direction = kind == "in" ? PowerDirection::In : PowerDirection::Out;
    if (node.attribute("direction")) {
      source.fail(node, "attribute 'direction' applies to power ports only");
    }
  } else {
    source.fail(node, "port kind must be 'power', 'in' or 'out', not '" + kind + "'");
  }
  port.spec.dimension = source.integer(node, "dimension", 1);
  if (port.spec.dimension < 1 || port.spec.dimension > kMaxPortDimension) {
    source.fail(
        node, port.spec.dimension < 1
                  ? "dimension must be at least 1, not " + std::to_string(port.spec.dimension)
                  : "dimension " + std::to_string(port.spec.dimension) + " is over the limit of " +
                        std::to_string(kMaxPortDimension));
  }
  port.side = source.optional(node, "side").value_or("left");
  if (port.side != "left" && port.side != "right" && port.side != "top" && port.side != "bottom") {
    source.fail(node, "side must be 'left', 'right', 'top' or 'bottom', not '" + port.side + "'");
  }
  port.offset = source.number(node, "offset", 0.5);
  if (port.offset < 0.0 || port.offset > 1.0) {
    source.fail(node, "offset must lie between 0 and 1");
  }
  if (position != nullptr) {
    position->x = source.number(node, "x", 0.0);
    position->y = source.number(node, "y", 0.0);
  }
  return port;
}

void checkUniquePorts(const XmlSource& source, const std::vector<pugi::xml_node>& nodes,
                      const std::vector<Port>& ports) {
  NameIndex seen;
  for (std::size_t i = 0; i < ports.size(); ++i) {
    if (const auto first = seen.add(ports[i].spec.name, source.line(nodes[i]))) {
      source.fail(nodes[i], "duplicate port name '" + ports[i].spec.name + "' (first on line " +
                                std::to_string(*first) + ")");
    }
  }
}

Parameter readParameter(const XmlSource& source, pugi::xml_node node) {
  source.allowOnly(node, {"name", "value", "units"});
  Parameter parameter;
  parameter.name = source.required(node, "name");
  if (!isIdentifier(parameter.name)) {
    source.fail(node, "parameter name '" + parameter.name + "' is not an identifier");
  }
  parameter.value = source.required(node, "value");
  parameter.units = source.optional(node, "units").value_or("");
  parameter.line = source.line(node);
  checkExpression(source, node, parameter.value);
  return parameter;
}

std::vector<Parameter> readParameters(const XmlSource& source,
                                      const std::vector<pugi::xml_node>& nodes) {
  std::vector<Parameter> out;
  NameIndex seen;
  for (pugi::xml_node node : nodes) {
    Parameter p = readParameter(source, node);
    if (const auto first = seen.add(p.name, p.line)) {
      source.fail(node, "duplicate parameter name '" + p.name + "' (first on line " +
                            std::to_string(*first) + ")");
    }
    out.push_back(std::move(p));
  }
  return out;
}

void checkExpression(const XmlSource& source, pugi::xml_node node, const std::string& text) {
  try {
    expr::parse(text);
  } catch (const expr::ParseError& e) {
    source.fail(node, e.what());
  }
}

}  // namespace bondsim::bondgraph::detail
