#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "bondsim/bondgraph/model.h"

namespace bondsim::diagram {

/// Width and height of a component's symbol before rotation, canvas units.
struct SymbolSize {
  double width = 40.0;   ///< canvas units
  double height = 30.0;  ///< canvas units
};

/// Where a port is drawn: its point on the symbol's edge and the outward unit direction.
struct PortAnchor {
  bondgraph::Point position;  ///< canvas units, in the document
  bondgraph::Point outward;   ///< unit vector pointing away from the symbol
};

/// An axis-aligned rectangle on the canvas, canvas units (y down).
struct Rect {
  double left = 0.0;    ///< smallest x
  double top = 0.0;     ///< smallest y
  double right = 0.0;   ///< largest x
  double bottom = 0.0;  ///< largest y
  /// True when the two rectangles share an area (touching edges do not count).
  bool overlaps(const Rect& o) const {
    return left < o.right && o.left < right && top < o.bottom && o.top < bottom;
  }
  /// The smallest rectangle holding both.
  Rect united(const Rect& o) const;
};

/// The length of a port stub drawn outward from the symbol's edge, canvas units.
inline constexpr double kPortStub = 10.0;
/// The point size of port labels on word models.
inline constexpr double kPortLabelPoints = 7.0;
/// The point size of the names drawn under elements and signal blocks.
inline constexpr double kNameLabelPoints = 8.0;
/// The height of a port label box, canvas units.
inline constexpr double kPortLabelHeight = 11.0;
/// The height of a name label box, canvas units.
inline constexpr double kNameLabelHeight = 14.0;

/// A generous estimate of the width of `text` in a sans font of `points` pt at 96 dpi,
/// canvas units (the modeller measures the real font; layouts use this).
double estimatedTextWidth(std::string_view text, double points);
/// The symbol size of a component with the given ports (as declared or drawn): word models grow
/// with title and ports, so that port labels on one side keep apart, and blocks with their ports.
SymbolSize symbolSize(const bondgraph::Component& component,
                      const std::vector<bondgraph::Port>& ports);
/// The side and offset of a fixed port (SE "p" on the right, TF "1" left and "2" right, ...).
bondgraph::Port placedFixedPort(bondgraph::ElementKind kind, const bondgraph::PortSpec& spec);
/// The ports as drawn. When two ports are declared at one and the same place: on a word model the
/// ports of that side are spread evenly along it (in declaration order); on other components all
/// ports are spread, inputs (power in, signal in) on the left and outputs on the right. Ports
/// declared at distinct places are returned as they are.
std::vector<bondgraph::Port> drawnPorts(bondgraph::ElementKind kind,
                                        std::vector<bondgraph::Port> ports);
/// Maps a point in symbol coordinates (centre = origin) through flip and rotation.
bondgraph::Point applyPlacement(const bondgraph::Placement& placement, bondgraph::Point local);
/// The anchor of `port` on `component` whose symbol has size `size`.
PortAnchor portAnchor(const bondgraph::Component& component, const bondgraph::Port& port,
                      SymbolSize size);
/// The symbol's outline on the canvas (turned and mirrored by the placement).
Rect bodyBox(const bondgraph::Component& component, SymbolSize size);
/// Whether the component draws its name under the symbol (elements and signal blocks).
bool hasNameLabel(const bondgraph::Component& component);
/// Whether the component labels its ports (word models).
bool hasPortLabels(const bondgraph::Component& component);
/// The box of the name under the symbol, for a text `textWidth` units wide.
Rect nameLabelBox(const bondgraph::Component& component, SymbolSize size, double textWidth);
/// The box of a port's label beside its stub, for a text `textWidth` units wide: outside the
/// symbol, above the stub on the left and right sides, right of it on the top and bottom.
Rect portLabelBox(const PortAnchor& anchor, double textWidth);
/// Everything a component draws (symbol, stubs, estimated labels), canvas units.
Rect footprint(const bondgraph::Component& component, const std::vector<bondgraph::Port>& ports);
/// The outward direction of a document port on the boundary (its side seen from inside).
bondgraph::Point documentPortOutward(const bondgraph::DocumentPort& port);
/// The nearest grid point, `grid` canvas units apart (grid <= 0 returns the point).
bondgraph::Point snapToGrid(bondgraph::Point p, double grid);

}  // namespace bondsim::diagram
