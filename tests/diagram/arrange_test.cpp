// the Graphviz layout: left-to-right signal flow, no overlapping footprints, the grid, routes
#include <gtest/gtest.h>

#include <clocale>
#include <cmath>
#include <stdexcept>

#include "bondsim/diagram/arrange.h"
#include "bondsim/diagram/geometry.h"
#include "comma_locale.h"
#include "port_maker.h"

namespace bondsim::diagram {
namespace {

using bondgraph::ElementKind;
using bondgraph::PortKind;
using bondgraph::PowerDirection;

using testing::port;

void add(bondgraph::Document& d, const std::string& name, ElementKind kind,
         std::vector<bondgraph::Port> ports = {}) {
  bondgraph::Component c;
  c.name = name;
  c.kind = kind;
  c.ports = std::move(ports);
  c.placement.position = {100, 100};  // all on one spot: a pile
  d.components.push_back(std::move(c));
}

void connect(std::vector<bondgraph::Connection>& list, const std::string& a, const std::string& pa,
             const std::string& b, const std::string& pb) {
  bondgraph::Connection c;
  c.from = {a, pa, -1};
  c.to = {b, pb, -1};
  list.push_back(c);
}

// a word-model document: a drive port in, SE -> 1 -> R and I, the flow measured and fed
// through a gain and an integrator to a position port out
bondgraph::Document sample() {
  bondgraph::Document d;
  bondgraph::DocumentPort in, out;
  in.port = port("drive", PortKind::SignalIn, PowerDirection::In);
  out.port = port("x", PortKind::SignalOut, PowerDirection::Out);
  d.ports = {in, out};
  add(d, "Source", ElementKind::SE, {port("u", PortKind::SignalIn, PowerDirection::In)});
  add(d, "J", ElementKind::OneJunction,
      {port("a", PortKind::Power, PowerDirection::In),
       port("r", PortKind::Power, PowerDirection::Out),
       port("m", PortKind::Power, PowerDirection::Out),
       port("v", PortKind::SignalOut, PowerDirection::Out)});
  add(d, "Friction", ElementKind::R);
  add(d, "Mass", ElementKind::I);
  add(d, "K", ElementKind::Gain);
  add(d, "Position", ElementKind::Integrator);
  connect(d.bonds, "Source", "p", "J", "a");
  connect(d.bonds, "J", "r", "Friction", "p");
  connect(d.bonds, "J", "m", "Mass", "p");
  connect(d.signals, "", "drive", "Source", "u");
  connect(d.signals, "J", "v", "K", "u");
  connect(d.signals, "K", "y", "Position", "u");
  connect(d.signals, "Position", "y", "", "x");
  return d;
}

std::vector<bondgraph::Port> portsOf(const bondgraph::Component& c) {
  std::vector<bondgraph::Port> ports;
  for (const auto& spec : bondgraph::fixedPorts(c.kind))
    ports.push_back(placedFixedPort(c.kind, spec));
  ports.insert(ports.end(), c.ports.begin(), c.ports.end());
  return ports;
}

TEST(DiagramArrange, ThePileComesApartWithRoomBetweenFootprints) {
  bondgraph::Document d = sample();
  applyArrangement(arrange(d, portsOf), d);
  std::vector<Rect> prints;
  for (const auto& c : d.components) prints.push_back(footprint(c, portsOf(c)));
  for (std::size_t i = 0; i < prints.size(); ++i)
    for (std::size_t j = i + 1; j < prints.size(); ++j) {
      // 10 units of room at least (nodesep and ranksep less the snap to the grid)
      Rect grown = prints[i];
      grown.left -= 10, grown.top -= 10, grown.right += 10, grown.bottom += 10;
      EXPECT_FALSE(grown.overlaps(prints[j]))
          << d.components[i].name << " and " << d.components[j].name;
    }
  for (const auto& c : d.components) {
    EXPECT_EQ(std::fmod(c.placement.position.x, 10.0), 0.0) << c.name;
    EXPECT_EQ(std::fmod(c.placement.position.y, 10.0), 0.0) << c.name;
  }
}

TEST(DiagramArrange, SignalsFlowLeftToRightAndDocumentPortsTakeTheOuterRanks) {
  bondgraph::Document d = sample();
  applyArrangement(arrange(d, portsOf), d);
  const auto x = [&](const std::string& n) { return d.component(n)->placement.position.x; };
  EXPECT_LT(x("Source"), x("J"));
  EXPECT_LT(x("J"), x("K"));
  EXPECT_LT(x("K"), x("Position"));
  EXPECT_LT(x("J"), x("Mass"));
  for (const auto& c : d.components) {
    EXPECT_LT(d.ports[0].position.x, c.placement.position.x) << c.name;
    EXPECT_GT(d.ports[1].position.x, c.placement.position.x) << c.name;
  }
  // the top-left footprint lies at the margin of 40 units (give or take the grid)
  double left = 1e9, top = 1e9;
  for (const auto& c : d.components) {
    const Rect f = footprint(c, portsOf(c));
    left = std::min(left, f.left), top = std::min(top, f.top);
  }
  for (const auto& p : d.ports) {
    left = std::min(left, p.position.x - 30), top = std::min(top, p.position.y - 22);
  }
  EXPECT_NEAR(left, 40, 5.01);
  EXPECT_NEAR(top, 40, 5.01);
}

TEST(DiagramArrange, EveryConnectionGetsARouteAndOldCornersGo) {
  bondgraph::Document d = sample();
  d.signals[1].route = {{-500, -500}, {900, 900}};
  const Arrangement a = arrange(d, portsOf);
  ASSERT_EQ(a.bondRoutes.size(), d.bonds.size());
  ASSERT_EQ(a.signalRoutes.size(), d.signals.size());
  ASSERT_EQ(a.components.size(), d.components.size());
  ASSERT_EQ(a.documentPorts.size(), d.ports.size());
  applyArrangement(a, d);
  for (const auto& p : d.signals[1].route) {
    EXPECT_GT(p.x, 0);
    EXPECT_GT(p.y, 0);
  }
}

TEST(DiagramArrange, AnArrangementForAnotherDocumentIsRefused) {
  bondgraph::Document d = sample();
  const Arrangement a = arrange(d, portsOf);
  add(d, "Extra", ElementKind::C);
  try {
    applyArrangement(a, d);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "the arrangement was made for another document");
  }
}

TEST(DiagramArrange, ADecimalCommaLocaleChangesNothing) {
  const Arrangement classic = arrange(sample(), portsOf);
  test_support::CommaLocale comma;
  if (!comma.active()) GTEST_SKIP() << "no de_DE or fr_FR locale, and localedef could not make one";
  ASSERT_STREQ(std::localeconv()->decimal_point, ",");
  const Arrangement local = arrange(sample(), portsOf);
  // and the layout leaves the program's locale as it found it
  EXPECT_STREQ(std::localeconv()->decimal_point, ",");
  EXPECT_EQ(local.components, classic.components);
  EXPECT_EQ(local.bondRoutes, classic.bondRoutes);
  EXPECT_EQ(local.signalRoutes, classic.signalRoutes);
}

}  // namespace
}  // namespace bondsim::diagram
