#include "bondsim/diagram/component_ports.h"

#include <exception>

#include "bondsim/diagram/geometry.h"

namespace bondsim::diagram {

std::vector<bondgraph::Port> componentPorts(const bondgraph::Component& c,
                                            const bondgraph::Library& library,
                                            const std::string& file) {
  if (!bondgraph::hasDeclaredPorts(c.kind)) {
    std::vector<bondgraph::Port> ports;
    for (const auto& spec : bondgraph::fixedPorts(c.kind))
      ports.push_back(placedFixedPort(c.kind, spec));
    // and the signal inputs that modulate the element (e.g. an SE driven by a controller)
    ports.insert(ports.end(), c.ports.begin(), c.ports.end());
    return ports;
  }
  if (!c.ports.empty() || c.reference.empty()) return c.ports;
  try {
    return library.find(c.reference, file, c.line, c.name).ports;
  } catch (const std::exception&) {
    return {};
  }
}

}  // namespace bondsim::diagram
