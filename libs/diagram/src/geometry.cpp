#include "bondsim/diagram/geometry.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace bondsim::diagram {

using bondgraph::ElementKind;
using bondgraph::Point;

namespace {

int sideIndex(const std::string& side) {
  return side == "left" ? 0 : side == "right" ? 1 : side == "top" ? 2 : 3;
}

bool isInput(const bondgraph::PortSpec& spec) {
  return spec.kind == bondgraph::PortKind::Power ? spec.direction == bondgraph::PowerDirection::In
                                                 : spec.kind == bondgraph::PortKind::SignalIn;
}

// the smallest length of a side along which ports at `offsets` keep `gap(i)` apart
double sideLength(std::vector<std::pair<double, double>> offsetsAndGaps) {
  std::sort(offsetsAndGaps.begin(), offsetsAndGaps.end());
  double need = 0;
  for (std::size_t i = 1; i < offsetsAndGaps.size(); ++i) {
    const double d = offsetsAndGaps[i].first - offsetsAndGaps[i - 1].first;
    if (d > 1e-9) need = std::max(need, offsetsAndGaps[i - 1].second / d);
  }
  return need;
}

}  // namespace

Rect Rect::united(const Rect& o) const {
  return {std::min(left, o.left), std::min(top, o.top), std::max(right, o.right),
          std::max(bottom, o.bottom)};
}

double estimatedTextWidth(std::string_view text, double points) {
  // 0.62 em a character is wider than DejaVu Sans' average, so the estimate errs large
  return 0.62 * points * (96.0 / 72.0) * static_cast<double>(text.size()) + 2.0;
}

SymbolSize symbolSize(const bondgraph::Component& c, const std::vector<bondgraph::Port>& declared) {
  const std::vector<bondgraph::Port> ports = drawnPorts(c.kind, declared);
  std::vector<std::pair<double, double>> perSide[4];
  for (const auto& p : ports) {
    const int s = sideIndex(p.side);
    const double gap =
        s < 2 ? kPortLabelHeight + 3.0 : estimatedTextWidth(p.spec.name, kPortLabelPoints) + 8.0;
    perSide[s].emplace_back(p.offset, gap);
  }
  const auto most = [&](int a, int b) {
    return static_cast<double>(std::max(perSide[a].size(), perSide[b].size()));
  };
  if (c.kind == ElementKind::Word) {
    const double title = 8.0 * static_cast<double>(c.name.size()) + 24.0;
    const double w = std::max(
        {90.0, title, 18.0 * most(2, 3) + 24.0, sideLength(perSide[2]), sideLength(perSide[3])});
    const double h =
        std::max({50.0, 18.0 * most(0, 1) + 20.0, sideLength(perSide[0]), sideLength(perSide[1])});
    return {std::ceil(w), std::ceil(h)};
  }
  // blocks grow with their inputs and outputs, 10 units a port
  if (c.kind == ElementKind::XTPlot || c.kind == ElementKind::XYPlot)
    return {64.0, std::max(48.0, 10.0 * most(0, 1) + 10.0)};
  if (bondgraph::isSignalBlock(c.kind)) return {48.0, std::max(34.0, 10.0 * most(0, 1) + 10.0)};
  return {36.0, 28.0};
}

bondgraph::Port placedFixedPort(ElementKind kind, const bondgraph::PortSpec& spec) {
  bondgraph::Port p;
  p.spec = spec;
  const bool outSide = spec.name == "2" || spec.name == "y" ||
                       ((kind == ElementKind::SE || kind == ElementKind::SF) && spec.name == "p");
  p.side = outSide ? "right" : "left";
  return p;
}

std::vector<bondgraph::Port> drawnPorts(ElementKind kind, std::vector<bondgraph::Port> ports) {
  if (ports.size() < 2) return ports;
  std::set<std::pair<std::string, double>> places;
  std::set<std::string> crowded;  // sides with two ports at one place
  for (const auto& p : ports)
    if (!places.insert({p.side, p.offset}).second) crowded.insert(p.side);
  if (crowded.empty()) return ports;
  if (kind == ElementKind::Word) {
    // a word model keeps its sides; a crowded side spreads its ports in declaration order
    for (const std::string& side : crowded) {
      std::size_t n = 0, i = 0;
      for (const auto& p : ports) n += p.side == side ? 1 : 0;
      for (auto& p : ports)
        if (p.side == side) p.offset = static_cast<double>(++i) / static_cast<double>(n + 1);
    }
    return ports;
  }
  // junctions, nodes and blocks: inputs on the left, outputs on the right
  std::size_t inputs = 0, outputs = 0;
  for (const auto& p : ports) (isInput(p.spec) ? inputs : outputs) += 1;
  std::size_t in = 0, out = 0;
  for (auto& p : ports) {
    const bool input = isInput(p.spec);
    p.side = input ? "left" : "right";
    const double n = static_cast<double>(input ? inputs : outputs);
    p.offset = static_cast<double>(input ? ++in : ++out) / (n + 1.0);
  }
  return ports;
}

Point applyPlacement(const bondgraph::Placement& placement, Point local) {
  double x = placement.flipped ? -local.x : local.x;
  double y = local.y;
  // clockwise on the y-down canvas
  for (int r = ((placement.rotation % 360) + 360) % 360; r >= 90; r -= 90) {
    const double nx = -y;
    y = x;
    x = nx;
  }
  return {x, y};
}

PortAnchor portAnchor(const bondgraph::Component& c, const bondgraph::Port& port, SymbolSize size) {
  const double w = size.width / 2, h = size.height / 2, o = std::clamp(port.offset, 0.0, 1.0);
  Point local{-w, -h + o * size.height}, out{-1, 0};
  if (port.side == "right") local = {w, -h + o * size.height}, out = {1, 0};
  if (port.side == "top") local = {-w + o * size.width, -h}, out = {0, -1};
  if (port.side == "bottom") local = {-w + o * size.width, h}, out = {0, 1};
  const Point p = applyPlacement(c.placement, local);
  return {{c.placement.position.x + p.x, c.placement.position.y + p.y},
          applyPlacement(c.placement, out)};
}

Rect bodyBox(const bondgraph::Component& c, SymbolSize size) {
  const bool turned = ((c.placement.rotation % 180) + 180) % 180 != 0;
  const double hw = (turned ? size.height : size.width) / 2;
  const double hh = (turned ? size.width : size.height) / 2;
  const Point p = c.placement.position;
  return {p.x - hw, p.y - hh, p.x + hw, p.y + hh};
}

bool hasNameLabel(const bondgraph::Component& c) {
  return c.kind != ElementKind::Word;
}

bool hasPortLabels(const bondgraph::Component& c) {
  return c.kind == ElementKind::Word;
}

Rect nameLabelBox(const bondgraph::Component& c, SymbolSize size, double textWidth) {
  const Rect body = bodyBox(c, size);
  const double cx = (body.left + body.right) / 2;
  return {cx - textWidth / 2, body.bottom + 1, cx + textWidth / 2,
          body.bottom + 1 + kNameLabelHeight};
}

Rect portLabelBox(const PortAnchor& a, double textWidth) {
  const Point p = a.position;
  if (a.outward.x > 0.5) return {p.x + 2, p.y - 12, p.x + 2 + textWidth, p.y - 1};
  if (a.outward.x < -0.5) return {p.x - 2 - textWidth, p.y - 12, p.x - 2, p.y - 1};
  if (a.outward.y < -0.5) return {p.x + 3, p.y - 12, p.x + 3 + textWidth, p.y - 1};
  return {p.x + 3, p.y + 1, p.x + 3 + textWidth, p.y + 12};
}

Rect footprint(const bondgraph::Component& c, const std::vector<bondgraph::Port>& ports) {
  const SymbolSize size = symbolSize(c, ports);
  Rect r = bodyBox(c, size);
  for (const auto& p : drawnPorts(c.kind, ports)) {
    const PortAnchor a = portAnchor(c, p, size);
    const Point s{a.position.x + a.outward.x * kPortStub, a.position.y + a.outward.y * kPortStub};
    r = r.united({std::min(s.x, a.position.x) - 4, std::min(s.y, a.position.y) - 4,
                  std::max(s.x, a.position.x) + 4, std::max(s.y, a.position.y) + 4});
    if (hasPortLabels(c))
      r = r.united(portLabelBox(a, estimatedTextWidth(p.spec.name, kPortLabelPoints)));
  }
  if (hasNameLabel(c))
    r = r.united(nameLabelBox(c, size, estimatedTextWidth(c.name, kNameLabelPoints)));
  return r;
}

Point documentPortOutward(const bondgraph::DocumentPort& port) {
  if (port.port.side == "right") return {1, 0};
  if (port.port.side == "top") return {0, -1};
  if (port.port.side == "bottom") return {0, 1};
  return {-1, 0};
}

Point snapToGrid(Point p, double grid) {
  if (grid <= 0) return p;
  return {std::round(p.x / grid) * grid + 0.0, std::round(p.y / grid) * grid + 0.0};
}

}  // namespace bondsim::diagram
