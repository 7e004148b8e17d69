#include "bondsim/diagram/arrange.h"

#include <graphviz/gvc.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>

#include "bondsim/diagram/geometry.h"
#include "graphviz_graph.h"

namespace bondsim::diagram {

using bondgraph::Point;

namespace {

constexpr double kMargin = 40.0;  // canvas units from the origin to the top-left footprint
constexpr double kGrid = 10.0;

// the compass point of Graphviz for a port's outward direction
const char* compass(Point outward) {
  if (outward.x > 0.5) return "e";
  if (outward.x < -0.5) return "w";
  if (outward.y < -0.5) return "n";
  return "s";
}

bool bringsIn(const bondgraph::PortSpec& spec) {
  return spec.kind == bondgraph::PortKind::Power ? spec.direction == bondgraph::PowerDirection::In
                                                 : spec.kind == bondgraph::PortKind::SignalIn;
}

// a document port's box: its mark and the label under it (see the modeller's DocumentPortItem)
constexpr double kDocumentPortWidth = 60.0, kDocumentPortHeight = 44.0;

}  // namespace

Arrangement arrange(const bondgraph::Document& d, const PortLookup& portsOf) {
  // Graphviz keeps global state: one layout at a time
  static std::mutex one;
  const std::lock_guard<std::mutex> lock(one);
  detail::Graph g;
  g.set("rankdir", "LR");
  g.set("nodesep", "0.3");   // inches: 22 canvas units between footprints in a rank
  g.set("ranksep", "0.45");  // inches: 32 units between ranks
  g.set("splines", "polyline");

  struct Placed {
    Agnode_t* node = nullptr;
    Point centreOffset;  // footprint centre minus symbol centre, canvas units
    std::vector<bondgraph::Port> ports;
  };
  std::map<std::string, Placed> components;
  for (const auto& c : d.components) {
    bondgraph::Component origin;
    origin.name = c.name;
    origin.kind = c.kind;
    origin.placement = c.placement;
    origin.placement.position = {0, 0};
    Placed p;
    p.ports = drawnPorts(c.kind, portsOf(c));
    const Rect f = footprint(origin, p.ports);
    p.centreOffset = {(f.left + f.right) / 2, (f.top + f.bottom) / 2};
    p.node = g.addBox("c:" + c.name, f.right - f.left, f.bottom - f.top);
    components[c.name] = std::move(p);
  }
  std::map<std::string, Agnode_t*> docPorts;
  for (const auto& p : d.ports) {
    Agnode_t* n = g.addBox("p:" + p.port.spec.name, kDocumentPortWidth, kDocumentPortHeight);
    g.putInRank(n, bringsIn(p.port.spec) ? "min" : "max");
    docPorts[p.port.spec.name] = n;
  }

  const auto endNode = [&](const bondgraph::EndPoint& e) -> Agnode_t* {
    if (e.component.empty()) {
      const auto it = docPorts.find(e.port);
      return it == docPorts.end() ? nullptr : it->second;
    }
    const auto it = components.find(e.component);
    return it == components.end() ? nullptr : it->second.node;
  };
  const auto endCompass = [&](const bondgraph::EndPoint& e) -> std::string {
    if (e.component.empty()) return {};
    const auto it = components.find(e.component);
    const bondgraph::Component* c = d.component(e.component);
    for (const auto& p : it->second.ports) {
      if (p.spec.name != e.port) continue;
      bondgraph::Component at;
      at.placement = c->placement;
      return compass(portAnchor(at, p, symbolSize(*c, it->second.ports)).outward);
    }
    return {};
  };
  std::vector<Agedge_t*> bondEdges, signalEdges;
  for (bool signal : {false, true}) {
    const auto& list = signal ? d.signals : d.bonds;
    auto& edges = signal ? signalEdges : bondEdges;
    for (std::size_t i = 0; i < list.size(); ++i) {
      Agnode_t* from = endNode(list[i].from);
      Agnode_t* to = endNode(list[i].to);
      if (from == nullptr || to == nullptr || from == to) {
        edges.push_back(nullptr);
        continue;
      }
      edges.push_back(g.addEdge(from, to, (signal ? "s" : "b") + std::to_string(i),
                                endCompass(list[i].from), endCompass(list[i].to), signal ? 1 : 5));
    }
  }
  g.layout();

  // Graphviz's y points up; the canvas's down. Shift the top-left footprint to the margin.
  const detail::Box bb = g.boundingBox();
  double minX = 1e300, minY = 1e300;
  const auto canvas = [&](Point p) { return Point{p.x, bb.top - p.y}; };
  const auto track = [&](Agnode_t* n) {
    const detail::Box b = g.nodeBox(n);
    minX = std::min(minX, b.left);
    minY = std::min(minY, bb.top - b.top);
  };
  for (const auto& [name, p] : components) track(p.node);
  for (const auto& [name, n] : docPorts) track(n);
  const Point shift{kMargin - minX, kMargin - minY};
  const auto place = [&](Point graphvizPoint, Point less) {
    const Point c = canvas(graphvizPoint);
    return snapToGrid({c.x + shift.x - less.x, c.y + shift.y - less.y}, kGrid);
  };

  Arrangement a;
  for (const auto& c : d.components) {
    const Placed& p = components.at(c.name);
    a.components.push_back(place(g.nodeCentre(p.node), p.centreOffset));
  }
  for (const auto& p : d.ports)
    a.documentPorts.push_back(place(g.nodeCentre(docPorts.at(p.port.spec.name)), {}));
  for (bool signal : {false, true}) {
    auto& routes = signal ? a.signalRoutes : a.bondRoutes;
    for (Agedge_t* e : signal ? signalEdges : bondEdges) {
      std::vector<Point> route;
      if (e != nullptr) {
        for (const Point& q : g.edgeCorners(e)) {
          const Point c = canvas(q);
          route.push_back({std::round(c.x + shift.x), std::round(c.y + shift.y)});
        }
      }
      routes.push_back(std::move(route));
    }
  }
  return a;
}

void applyArrangement(const Arrangement& a, bondgraph::Document& d) {
  if (a.components.size() != d.components.size() || a.documentPorts.size() != d.ports.size() ||
      a.bondRoutes.size() != d.bonds.size() || a.signalRoutes.size() != d.signals.size())
    throw std::invalid_argument("the arrangement was made for another document");
  for (std::size_t i = 0; i < d.components.size(); ++i)
    d.components[i].placement.position = a.components[i];
  for (std::size_t i = 0; i < d.ports.size(); ++i) d.ports[i].position = a.documentPorts[i];
  for (std::size_t i = 0; i < d.bonds.size(); ++i) d.bonds[i].route = a.bondRoutes[i];
  for (std::size_t i = 0; i < d.signals.size(); ++i) d.signals[i].route = a.signalRoutes[i];
}

}  // namespace bondsim::diagram
