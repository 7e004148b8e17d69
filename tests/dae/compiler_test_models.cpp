#include "compiler_test_models.h"

#include <bondsim/expr/printer.h>

#include <memory>

namespace bondsim::dae::test {

using bondgraph::Component;
using bondgraph::Document;
using bondgraph::ElementKind;
using bondgraph::Model;
using bondgraph::PortKind;
using bondgraph::PowerDirection;

bondgraph::Port powerPort(const std::string& name, PowerDirection d, int dim) {
  bondgraph::Port p;
  p.spec = {name, PortKind::Power, d, dim};
  return p;
}

bondgraph::Port signalPort(const std::string& name, PortKind kind, int dim) {
  bondgraph::Port p;
  p.spec = {name, kind, PowerDirection::In, dim};
  return p;
}

Component element(const std::string& name, ElementKind kind,
                  std::vector<std::pair<std::string, std::string>> properties) {
  Component c;
  c.name = name;
  c.kind = kind;
  for (auto& [k, v] : properties) c.properties.push_back({k, v});
  return c;
}

Component withPorts(const std::string& name, ElementKind kind, std::vector<bondgraph::Port> ports,
                    std::vector<std::pair<std::string, std::string>> properties) {
  Component c = element(name, kind, std::move(properties));
  c.ports = std::move(ports);
  return c;
}

bondgraph::EndPoint at(const std::string& component, const std::string& port, int index) {
  return {component, port, index};
}

void bond(Document& doc, bondgraph::EndPoint from, bondgraph::EndPoint to) {
  doc.bonds.push_back({std::move(from), std::move(to), {}, 0});
}

void signal(Document& doc, bondgraph::EndPoint from, bondgraph::EndPoint to) {
  doc.signals.push_back({std::move(from), std::move(to), {}, 0});
}

bondgraph::Parameter parameter(const std::string& name, const std::string& value,
                               const std::string& units) {
  return {name, value, units, 0};
}

namespace {

// locale-independent shortest text of a number (indices use std::to_string)
std::string number(double v) {
  return expr::formatNumber(v);
}
std::string number(int v) {
  return std::to_string(v);
}

const auto In = PowerDirection::In;
const auto Out = PowerDirection::Out;

// a 1-junction with one entering port "in" and leaving ports `outs`
Component oneJunction(const std::string& name, const std::vector<std::string>& outs,
                      ElementKind kind = ElementKind::OneJunction) {
  std::vector<bondgraph::Port> ports{powerPort("in", In)};
  for (const auto& o : outs) ports.push_back(powerPort(o, Out));
  return withPorts(name, kind, ports);
}

}  // namespace

Model seriesRlc(double V, double R, double L, double C) {
  Model m;
  m.name = "rlc";
  Document& d = m.root;
  d.parameters = {parameter("V", number(V), "V"), parameter("R", number(R), "Ohm"),
                  parameter("L", number(L), "H"), parameter("Cap", number(C), "F")};
  d.components.push_back(element("Source", ElementKind::SE, {{"e", "V"}}));
  d.components.push_back(oneJunction("J", {"r", "i", "c"}));
  d.components.push_back(element("Res", ElementKind::R, {{"e", "R*f"}}));
  d.components.push_back(element("Ind", ElementKind::I, {{"f", "p/L"}}));
  d.components.push_back(element("Cap", ElementKind::C, {{"e", "q/Cap"}}));
  bond(d, at("Source", "p"), at("J", "in"));
  bond(d, at("J", "r"), at("Res", "p"));
  bond(d, at("J", "i"), at("Ind", "p"));
  bond(d, at("J", "c"), at("Cap", "p"));
  m.outputs = {{"q", "Cap.q", 0, ""}, {"i", "J.f", 0, ""}};
  return m;
}

Model massSpringDamper(double mass, double k, double b, double x0) {
  Model m;
  m.name = "msd";
  Document& d = m.root;
  d.parameters = {parameter("m", number(mass), "kg"), parameter("k", number(k), "N/m"),
                  parameter("b", number(b), "N s/m"), parameter("x0", number(x0), "m")};
  d.components.push_back(
      withPorts("J", ElementKind::OneJunction,
                {powerPort("mass", Out), powerPort("spring", Out), powerPort("damper", Out)}));
  d.components.push_back(element("Mass", ElementKind::I, {{"f", "p/m"}}));
  d.components.push_back(element("Spring", ElementKind::C, {{"e", "k*q"}, {"q0", "x0"}}));
  d.components.push_back(element("Damper", ElementKind::R, {{"e", "b*f"}}));
  bond(d, at("J", "mass"), at("Mass", "p"));
  bond(d, at("J", "spring"), at("Spring", "p"));
  bond(d, at("J", "damper"), at("Damper", "p"));
  m.outputs = {{"x", "Spring.q", 0, ""}, {"v", "Mass.f", 0, ""}};
  return m;
}

Model dcMotorGearLoad(double U, double R, double k, double Jm, double bm, double gear, double JL,
                      double bL) {
  Model m;
  m.name = "dc-motor";
  Document& d = m.root;
  d.parameters = {parameter("U", number(U), "V"),     parameter("Ra", number(R), "Ohm"),
                  parameter("k", number(k), "N m/A"), parameter("Jm", number(Jm)),
                  parameter("bm", number(bm)),        parameter("n", number(gear)),
                  parameter("JL", number(JL)),        parameter("bL", number(bL))};
  d.components.push_back(element("Supply", ElementKind::SE, {{"e", "U"}}));
  d.components.push_back(oneJunction("Jel", {"r", "gy"}));
  d.components.push_back(element("Armature", ElementKind::R, {{"e", "Ra*f"}}));
  d.components.push_back(element("Motor", ElementKind::GY, {{"r", "k"}}));
  d.components.push_back(oneJunction("Jm", {"rotor", "friction", "gear"}));
  d.components.push_back(element("Rotor", ElementKind::I, {{"f", "p/Jm"}}));
  d.components.push_back(element("Bearing", ElementKind::R, {{"e", "bm*f"}}));
  d.components.push_back(element("Gear", ElementKind::TF, {{"m", "n"}}));
  d.components.push_back(oneJunction("Jl", {"inertia", "friction"}));
  d.components.push_back(element("Load", ElementKind::I, {{"f", "p/JL"}}));
  d.components.push_back(element("Drag", ElementKind::R, {{"e", "bL*f"}}));
  bond(d, at("Supply", "p"), at("Jel", "in"));
  bond(d, at("Jel", "r"), at("Armature", "p"));
  bond(d, at("Jel", "gy"), at("Motor", "1"));
  bond(d, at("Motor", "2"), at("Jm", "in"));
  bond(d, at("Jm", "rotor"), at("Rotor", "p"));
  bond(d, at("Jm", "friction"), at("Bearing", "p"));
  bond(d, at("Jm", "gear"), at("Gear", "1"));
  bond(d, at("Gear", "2"), at("Jl", "in"));
  bond(d, at("Jl", "inertia"), at("Load", "p"));
  bond(d, at("Jl", "friction"), at("Drag", "p"));
  m.outputs = {{"wm", "Jm.f", 0, ""}, {"wl", "Load.f", 0, ""}};
  return m;
}

Model vectorRc(const std::string& cOverride) {
  // innermost: two 1-junctions, each with an R and a C, behind port Q (dimension 2)
  auto cells = std::make_unique<Document>();
  cells->ports.push_back({powerPort("Q", In, 2), {}});
  for (int i = 0; i < 2; ++i) {
    const std::string s = number(i);
    cells->components.push_back(oneJunction("J" + s, {"r", "c"}));
    cells->components.push_back(element("R" + s, ElementKind::R, {{"e", "Rv*f"}}));
    cells->components.push_back(element("C" + s, ElementKind::C, {{"e", "q/Cv"}}));
    bond(*cells, at("", "Q", i), at("J" + s, "in"));
    bond(*cells, at("J" + s, "r"), at("R" + s, "p"));
    bond(*cells, at("J" + s, "c"), at("C" + s, "p"));
  }
  Component inner;
  inner.name = "Cells";
  inner.kind = ElementKind::Word;
  inner.ports = {powerPort("Q", In, 2)};
  inner.document = std::move(cells);
  // the pair: parameters with defaults, a whole-port bond into the cells
  auto pairDoc = std::make_unique<Document>();
  pairDoc->parameters = {parameter("Rv", "1", "Ohm"), parameter("Cv", "1", "F")};
  pairDoc->ports.push_back({powerPort("P", In, 2), {}});
  pairDoc->components.push_back(std::move(inner));
  bond(*pairDoc, at("", "P"), at("Cells", "Q"));
  Component pair;
  pair.name = "Pair";
  pair.kind = ElementKind::Word;
  pair.ports = {powerPort("P", In, 2)};
  pair.document = std::move(pairDoc);
  if (!cOverride.empty()) pair.parameters.push_back(parameter("Cv", cOverride, "F"));

  Model m;
  m.name = "vector-rc";
  Document& d = m.root;
  d.parameters = {parameter("Cbig", "4", "F"), parameter("Rv", "100", "Ohm")};
  d.components.push_back(element("U0", ElementKind::SE, {{"e", "1"}}));
  d.components.push_back(element("U1", ElementKind::SE, {{"e", "2"}}));
  d.components.push_back(std::move(pair));
  bond(d, at("U0", "p"), at("Pair", "P", 0));
  bond(d, at("U1", "p"), at("Pair", "P", 1));
  m.outputs = {{"q0", "Pair.Cells.C0.q", 0, ""}, {"q1", "Pair.Cells.C1.q", 0, ""}, {"f1", "Pair.P.1.f", 0, ""}};
  return m;
}

Model rotatingSawtooth(double omega, double theta0) {
  Model m;
  m.name = "sawtooth";
  Document& d = m.root;
  d.parameters = {parameter("omega", number(omega), "rad/s")};
  d.components.push_back(element("Speed", ElementKind::Input, {{"y", "omega"}}));
  d.components.push_back(element("Angle", ElementKind::Integrator, {{"y0", number(theta0)}}));
  d.components.push_back(element("Lever", ElementKind::Gain, {{"k", "1"}}));
  d.components.push_back(
      withPorts("Switch", ElementKind::Function,
                {signalPort("theta", PortKind::SignalIn), signalPort("s", PortKind::SignalOut)},
                {{"s", "mod(theta + pi/6, pi/3)"}}));
  d.components.push_back(
      withPorts("Split", ElementKind::Node,
                {signalPort("u", PortKind::SignalIn), signalPort("a", PortKind::SignalOut),
                 signalPort("b", PortKind::SignalOut)}));
  d.components.push_back(element("Area", ElementKind::Integrator));
  d.components.push_back(
      withPorts("Plot", ElementKind::XTPlot,
                {signalPort("s", PortKind::SignalIn), signalPort("area", PortKind::SignalIn)}));
  signal(d, at("Speed", "y"), at("Angle", "u"));
  signal(d, at("Angle", "y"), at("Lever", "u"));
  signal(d, at("Lever", "y"), at("Switch", "theta"));
  signal(d, at("Switch", "s"), at("Split", "u"));
  signal(d, at("Split", "a"), at("Area", "u"));
  signal(d, at("Split", "b"), at("Plot", "s"));
  signal(d, at("Area", "y"), at("Plot", "area"));
  m.outputs = {{"s", "Switch.s", 0, ""}, {"area", "Area.y", 0, ""}, {"theta", "Angle.y", 0, ""}};
  return m;
}

}  // namespace bondsim::dae::test
