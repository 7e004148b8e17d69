// the diagram's geometry: drawn ports, symbol sizes that keep port labels apart, label boxes
#include <gtest/gtest.h>

#include "bondsim/diagram/geometry.h"
#include "port_maker.h"

namespace bondsim::diagram {
namespace {

using bondgraph::ElementKind;
using bondgraph::PortKind;
using bondgraph::PowerDirection;

using testing::port;

bondgraph::Component component(ElementKind kind, const std::string& name) {
  bondgraph::Component c;
  c.kind = kind;
  c.name = name;
  return c;
}

TEST(DiagramGeometry, PortsDeclaredAtOnePlaceOnAJunctionSpreadInputsLeftOutputsRight) {
  const auto drawn = drawnPorts(ElementKind::OneJunction,
                                {port("a", PortKind::Power, PowerDirection::In, "left", 0.5),
                                 port("r", PortKind::Power, PowerDirection::Out, "left", 0.5),
                                 port("l", PortKind::Power, PowerDirection::Out, "left", 0.5),
                                 port("w", PortKind::SignalOut, PowerDirection::Out, "left", 0.5)});
  ASSERT_EQ(drawn.size(), 4u);
  EXPECT_EQ(drawn[0].side, "left");
  EXPECT_DOUBLE_EQ(drawn[0].offset, 0.5);
  for (int i = 1; i < 4; ++i) {
    EXPECT_EQ(drawn[i].side, "right") << drawn[i].spec.name;
    EXPECT_DOUBLE_EQ(drawn[i].offset, i / 4.0) << drawn[i].spec.name;
  }
}

TEST(DiagramGeometry, PortsAtDistinctPlacesStayWhereTheyWereDeclared) {
  const std::vector<bondgraph::Port> declared{
      port("a", PortKind::Power, PowerDirection::In, "top", 0.5),
      port("b", PortKind::Power, PowerDirection::Out, "bottom", 0.5)};
  const auto drawn = drawnPorts(ElementKind::ZeroJunction, declared);
  EXPECT_EQ(drawn, declared);
}

TEST(DiagramGeometry, ACrowdedSideOfAWordModelSpreadsInOrderAndKeepsItsSide) {
  const auto drawn = drawnPorts(ElementKind::Word,
                                {port("axle", PortKind::Power, PowerDirection::Out, "right", 0.5),
                                 port("vX", PortKind::SignalIn, PowerDirection::In, "left", 0.5),
                                 port("vY", PortKind::SignalIn, PowerDirection::In, "left", 0.5),
                                 port("w", PortKind::SignalIn, PowerDirection::In, "left", 0.5)});
  EXPECT_EQ(drawn[0].side, "right");
  EXPECT_DOUBLE_EQ(drawn[0].offset, 0.5);
  for (int i = 1; i < 4; ++i) {
    EXPECT_EQ(drawn[i].side, "left");
    EXPECT_DOUBLE_EQ(drawn[i].offset, i / 4.0);
  }
}

TEST(DiagramGeometry, TopPortLabelsOfAWordModelKeepApart) {
  // the paper's Chassis: Axle1..Axle3 on top, close together
  std::vector<bondgraph::Port> ports;
  for (int i = 1; i <= 3; ++i)
    ports.push_back(port("Axle" + std::to_string(i), PortKind::Power, PowerDirection::Out, "top",
                         0.2 + 0.15 * i));
  const bondgraph::Component c = component(ElementKind::Word, "Chassis");
  const SymbolSize size = symbolSize(c, ports);
  std::vector<Rect> labels;
  for (const auto& p : ports)
    labels.push_back(
        portLabelBox(portAnchor(c, p, size), estimatedTextWidth(p.spec.name, kPortLabelPoints)));
  for (std::size_t i = 0; i < labels.size(); ++i)
    for (std::size_t j = i + 1; j < labels.size(); ++j)
      EXPECT_FALSE(labels[i].overlaps(labels[j])) << "labels " << i << " and " << j;
  // 0.15 of the width holds "AxleN" (5 characters) and a gap
  EXPECT_GE(size.width * 0.15, estimatedTextWidth("Axle1", kPortLabelPoints) + 8.0 - 1e-9);
}

TEST(DiagramGeometry, BlocksGrowWithTheirPorts) {
  std::vector<bondgraph::Port> ports;
  for (int i = 0; i < 20; ++i)
    ports.push_back(
        port("u" + std::to_string(i), PortKind::SignalIn, PowerDirection::In, "left", 0.5));
  const SymbolSize size = symbolSize(component(ElementKind::Ipc, "Pipe"), ports);
  EXPECT_DOUBLE_EQ(size.width, 48.0);
  EXPECT_DOUBLE_EQ(size.height, 210.0);
}

TEST(DiagramGeometry, LabelBoxesSitOutsideTheSymbolBesideTheirStubs) {
  const bondgraph::Component c = component(ElementKind::Word, "W");
  const SymbolSize size{100, 60};
  const Rect body = bodyBox(c, size);
  const Rect right = portLabelBox(
      portAnchor(c, port("y", PortKind::SignalOut, PowerDirection::Out, "right", 0.5), size), 20);
  EXPECT_DOUBLE_EQ(right.left, body.right + 2);
  EXPECT_DOUBLE_EQ(right.bottom, -1);
  const Rect left = portLabelBox(
      portAnchor(c, port("u", PortKind::SignalIn, PowerDirection::In, "left", 0.5), size), 20);
  EXPECT_DOUBLE_EQ(left.right, body.left - 2);
  const Rect bottom = portLabelBox(
      portAnchor(c, port("g", PortKind::Power, PowerDirection::In, "bottom", 0.5), size), 20);
  EXPECT_DOUBLE_EQ(bottom.top, body.bottom + 1);
  EXPECT_DOUBLE_EQ(bottom.left, 3);
  EXPECT_FALSE(body.overlaps(right) || body.overlaps(left) || body.overlaps(bottom));
}

TEST(DiagramGeometry, ATurnedSymbolSwapsItsExtents) {
  bondgraph::Component c = component(ElementKind::Word, "W");
  c.placement.position = {100, 50};
  c.placement.rotation = 90;
  const Rect r = bodyBox(c, {100, 60});
  EXPECT_DOUBLE_EQ(r.left, 70);
  EXPECT_DOUBLE_EQ(r.right, 130);
  EXPECT_DOUBLE_EQ(r.top, 0);
  EXPECT_DOUBLE_EQ(r.bottom, 100);
}

TEST(DiagramGeometry, TheFootprintHoldsTheNameUnderAnElement) {
  bondgraph::Component c = component(ElementKind::C, "Spring");
  const std::vector<bondgraph::Port> ports{
      placedFixedPort(ElementKind::C, {"p", PortKind::Power, PowerDirection::In, 1})};
  const Rect f = footprint(c, ports);
  const Rect name =
      nameLabelBox(c, symbolSize(c, ports), estimatedTextWidth("Spring", kNameLabelPoints));
  EXPECT_LE(f.left, name.left);
  EXPECT_GE(f.bottom, name.bottom);
  EXPECT_LE(f.left, -18 - kPortStub);  // the stub of p, on the left
}

}  // namespace
}  // namespace bondsim::diagram
