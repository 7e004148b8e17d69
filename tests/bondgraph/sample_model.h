// an in-memory model that uses every element and attribute of the file format
#pragma once

#include <string>

#include "bondsim/bondgraph/model.h"

namespace bondsim::bondgraph::testing {

inline Port port(const std::string& name, PortKind kind, PowerDirection direction, int dimension,
                 const std::string& side, double offset) {
  Port p;
  p.spec = {name, kind,
            kind == PortKind::SignalIn    ? PowerDirection::In
            : kind == PortKind::SignalOut ? PowerDirection::Out
                                          : direction,
            dimension};
  p.side = side;
  p.offset = offset;
  return p;
}

inline Port power(const std::string& name, PowerDirection d, int dimension = 1,
                  const std::string& side = "left", double offset = 0.5) {
  return port(name, PortKind::Power, d, dimension, side, offset);
}

inline Port signal(const std::string& name, PortKind kind, int dimension = 1,
                   const std::string& side = "right", double offset = 0.5) {
  return port(name, kind, PowerDirection::In, dimension, side, offset);
}

inline Component component(const std::string& name, ElementKind kind, double x, double y) {
  Component c;
  c.name = name;
  c.kind = kind;
  c.placement.position = {x, y};
  return c;
}

/// A valid model with every kind, every port attribute, an inline word model with
/// document ports, library references with and without ports, routes and indices.
inline Model sampleModel() {
  Model m;
  m.name = "every \"thing\" & <more>";
  m.description =
      "Line one & <two>\n\tindented \"quoted\" line; umlauts: \xc3\xa4\xc3\xb6\xc3\xbc\r\nend";
  m.libraryPaths = {"../library", "/opt/bondsim/lib with spaces"};
  m.run = {12.5, 0.1, 0.003, 1e-9, 2.5e-7, true};
  m.root.parameters = {{"m", "4.0", "kg", 0},
                       {"g", "9.81", "", 0},
                       {"w", "2*pi*m > 1 && g < 10 ? 1 : 0", "rad/s", 0}};

  Document& d = m.root;
  Component se = component("Src", ElementKind::SE, -12.25, 0.1);
  se.properties = {{"e", "m*g*sin(w*t)"}};
  se.parameters = {{"local", "3", "N", 0}};
  Component j1 = component("J1", ElementKind::OneJunction, 100, 200);
  j1.placement.rotation = 90;
  j1.placement.flipped = true;
  j1.ports = {power("a", PowerDirection::In, 1, "left", 0),
              power("b", PowerDirection::Out, 1, "right", 1),
              power("c", PowerDirection::Out, 1, "top", 0.25),
              signal("flow", PortKind::SignalOut, 1, "bottom", 0.75)};
  Component c = component("C1", ElementKind::C, 300, 1e6);
  c.placement.rotation = 180;
  c.properties = {{"e", "q/1e-3"}, {"q0", "0.5"}};
  Component r = component("R1", ElementKind::R, 1.0 / 3.0, 2e-300);
  r.placement.rotation = 270;
  r.properties = {{"f", "e/10"}};
  // an inline word model with a 2-D power port and a signal output
  Component word = component("Body", ElementKind::Word, 500, 200);
  word.ports = {power("p", PowerDirection::In, 2, "left", 0.5), signal("x", PortKind::SignalOut)};
  word.parameters = {{"k", "2*m", "N/m", 0}};
  auto inner = std::make_unique<Document>();
  inner->parameters = {{"k", "1", "N/m", 0}};
  inner->ports = {{power("p", PowerDirection::In, 2, "left", 0.5), {10, 150}},
                  {signal("x", PortKind::SignalOut), {590.5, 150}}};
  Component k1 = component("K1", ElementKind::C, 200, 100);
  k1.properties = {{"e", "k*q"}};
  Component k2 = component("K2", ElementKind::I, 200, 300);
  k2.properties = {{"f", "p/k"}, {"p0", "-1"}};
  Component pos = component("Pos", ElementKind::Input, 400, 150);
  pos.properties = {{"y", "t"}};
  inner->components.push_back(std::move(k1));
  inner->components.push_back(std::move(k2));
  inner->components.push_back(std::move(pos));
  inner->bonds = {{{"", "p", 0}, {"K1", "p", -1}, {{50, 150}, {50, 100}}, 0},
                  {{"", "p", 1}, {"K2", "p", -1}, {}, 0}};
  inner->signals = {{{"Pos", "y", -1}, {"", "x", -1}, {}, 0}};
  word.document = std::move(inner);
  // library references: one with written ports, one without
  Component wheel = component("Wheel", ElementKind::Word, 700, 200);
  wheel.reference = "Wheel";
  wheel.ports = {power("hub", PowerDirection::In, 1, "top", 0.5)};
  Component extra = component("Spare", ElementKind::Word, 700, 400);
  extra.reference = "Wheel";
  extra.parameters = {{"radius", "0.3", "m", 0}};
  // signal blocks
  Component src = component("Ref", ElementKind::Input, 0, 500);
  src.properties = {{"y", "sin(t)"}};
  Component fn = component("Fn", ElementKind::Function, 100, 500);
  fn.ports = {signal("u", PortKind::SignalIn, 1, "left"), signal("y1", PortKind::SignalOut),
              signal("y2", PortKind::SignalOut, 1, "bottom", 0.1)};
  fn.properties = {{"y1", "u^2"}, {"y2", "abs(u)"}};
  Component sum = component("Sum", ElementKind::Summator, 200, 500);
  sum.ports = {signal("a", PortKind::SignalIn, 1, "left"),
               signal("b", PortKind::SignalIn, 1, "top"), signal("y", PortKind::SignalOut)};
  sum.properties = {{"signs", "+-"}};
  Component integ = component("Int", ElementKind::Integrator, 300, 500);
  integ.properties = {{"y0", "1.5"}};
  Component diff = component("Diff", ElementKind::Differentiator, 400, 500);
  Component gain = component("Gain", ElementKind::Gain, 500, 500);
  gain.properties = {{"k", "-2"}};
  Component node = component("Node", ElementKind::Node, 600, 500);
  node.ports = {signal("in", PortKind::SignalIn, 1, "left"), signal("o1", PortKind::SignalOut),
                signal("o2", PortKind::SignalOut, 1, "bottom")};
  Component xt = component("XT", ElementKind::XTPlot, 700, 500);
  xt.ports = {signal("a", PortKind::SignalIn, 1, "left"),
              signal("b", PortKind::SignalIn, 2, "top")};
  xt.properties = {{"title", "Speeds < 1 & > 0"}};
  Component xy = component("XY", ElementKind::XYPlot, 800, 500);
  xy.ports = {signal("x", PortKind::SignalIn, 1, "left"),
              signal("y", PortKind::SignalIn, 1, "left", 0.8)};
  Component ipc = component("Pipe", ElementKind::Ipc, 900, 500);
  ipc.ports = {signal("in", PortKind::SignalIn, 1, "left"), signal("out", PortKind::SignalOut, 3)};
  Component zero = component("Z", ElementKind::ZeroJunction, 300, 300);
  zero.ports = {power("a", PowerDirection::In), power("b", PowerDirection::Out, 1, "right")};
  Component sf = component("Flow", ElementKind::SF, 200, 300);
  sf.properties = {{"f", "0"}};
  Component tf = component("TF1", ElementKind::TF, 400, 300);
  tf.properties = {{"m", "0.5"}};
  Component gy = component("GY1", ElementKind::GY, 500, 300);
  gy.properties = {{"r", "2"}};
  Component sink = component("Sink", ElementKind::R, 600, 300);
  sink.properties = {{"e", "f"}};
  for (Component* x : {&se,   &j1,   &c,    &r,  &word, &wheel, &extra, &src, &fn, &sum, &integ,
                       &diff, &gain, &node, &xt, &xy,   &ipc,   &zero,  &sf,  &tf, &gy,  &sink}) {
    d.components.push_back(std::move(*x));
  }
  d.bonds = {{{"Src", "p", -1}, {"J1", "a", -1}, {{50, 0.1}, {50, 200}}, 0},
             {{"J1", "b", -1}, {"C1", "p", -1}, {}, 0},
             {{"J1", "c", -1}, {"Wheel", "hub", -1}, {{100, 120}}, 0},
             {{"Flow", "p", -1}, {"Z", "a", -1}, {}, 0},
             {{"Z", "b", -1}, {"TF1", "1", -1}, {}, 0},
             {{"TF1", "2", -1}, {"GY1", "1", -1}, {}, 0},
             {{"GY1", "2", -1}, {"Sink", "p", -1}, {}, 0}};
  d.signals = {{{"Ref", "y", -1}, {"Fn", "u", -1}, {}, 0},
               {{"Fn", "y1", -1}, {"Sum", "a", -1}, {}, 0},
               {{"J1", "flow", -1}, {"Sum", "b", -1}, {{100, 450}}, 0},
               {{"Sum", "y", -1}, {"Int", "u", -1}, {}, 0},
               {{"Int", "y", -1}, {"Diff", "u", -1}, {}, 0},
               {{"Diff", "y", -1}, {"Gain", "u", -1}, {}, 0},
               {{"Gain", "y", -1}, {"Node", "in", -1}, {}, 0},
               {{"Node", "o1", -1}, {"XT", "a", -1}, {}, 0},
               {{"Pipe", "out", 0}, {"XT", "b", 0}, {}, 0},
               {{"Pipe", "out", 2}, {"XT", "b", 1}, {}, 0},
               {{"Node", "o2", -1}, {"XY", "x", -1}, {}, 0},
               {{"Fn", "y2", -1}, {"XY", "y", -1}, {}, 0},
               {{"Body", "x", -1}, {"Pipe", "in", -1}, {}, 0}};
  m.outputs = {{"xc", "Body.x", 0, ""}, {"force", "C1.e*2 <= 3 ? 1 : 0", 0, ""}};
  return m;
}

}  // namespace bondsim::bondgraph::testing
