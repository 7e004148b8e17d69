#include "oscillator_chain_model.h"

#include <string>

namespace bondsim::dae::bench {

using bondgraph::Component;
using bondgraph::ElementKind;
using bondgraph::PortKind;
using bondgraph::PowerDirection;

namespace {

bondgraph::Port port(const std::string& name, PowerDirection d) {
  bondgraph::Port p;
  p.spec = {name, PortKind::Power, d, 1};
  return p;
}

Component component(const std::string& name, ElementKind kind, const char* property = nullptr,
                    const std::string& value = {}) {
  Component c;
  c.name = name;
  c.kind = kind;
  if (property != nullptr) c.properties.push_back({property, value});
  return c;
}

void bond(bondgraph::Document& d, const std::string& a, const std::string& pa, const std::string& b,
          const std::string& pb) {
  d.bonds.push_back({{a, pa, -1}, {b, pb, -1}, {}, 0});
}

}  // namespace

bondgraph::Model oscillatorChainModel(int sections) {
  bondgraph::Model m;
  m.name = "oscillator-chain";
  auto& d = m.root;
  d.parameters = {{"m", "1.5", "kg", 0},
                  {"k", "40", "N/m", 0},
                  {"b", "0.4", "N s/m", 0},
                  {"drag", "0.05", "N s/m", 0}};
  d.components.push_back(component("Drive", ElementKind::SE, "e", "sin(t) + 0.2*mod(t, 1)"));
  std::string previous = "Drive", previousPort = "p";
  for (int i = 0; i < sections; ++i) {
    const std::string s = std::to_string(i);
    const bool last = i + 1 == sections;
    // a mass with drag, then a spring-damper to the next mass (the last one to the wall)
    Component mass = component("M" + s, ElementKind::OneJunction);
    mass.ports = {port("in", PowerDirection::In), port("inertia", PowerDirection::Out),
                  port("drag", PowerDirection::Out), port("out", PowerDirection::Out)};
    d.components.push_back(std::move(mass));
    d.components.push_back(component("I" + s, ElementKind::I, "f", "p/m"));
    d.components.push_back(component("D" + s, ElementKind::R, "e", "drag*f"));
    Component spring = component("S" + s, ElementKind::ZeroJunction);
    spring.ports = {port("in", PowerDirection::In), port("spring", PowerDirection::Out),
                    port("damper", PowerDirection::Out)};
    if (!last) spring.ports.push_back(port("out", PowerDirection::Out));
    d.components.push_back(std::move(spring));
    d.components.push_back(component("K" + s, ElementKind::C, "e", "k*q"));
    d.components.push_back(component("B" + s, ElementKind::R, "e", "b*f"));
    bond(d, previous, previousPort, "M" + s, "in");
    bond(d, "M" + s, "inertia", "I" + s, "p");
    bond(d, "M" + s, "drag", "D" + s, "p");
    bond(d, "M" + s, "out", "S" + s, "in");
    bond(d, "S" + s, "spring", "K" + s, "p");
    bond(d, "S" + s, "damper", "B" + s, "p");
    previous = "S" + s;
    previousPort = "out";
  }
  m.outputs = {{"x0", "K0.q", 0, ""}};
  return m;
}

}  // namespace bondsim::dae::bench
