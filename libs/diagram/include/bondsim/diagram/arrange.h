#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "bondsim/bondgraph/model.h"

namespace bondsim::diagram {

/// Where an automatic layout puts a document's things; indices follow the document's lists.
struct Arrangement {
  std::vector<bondgraph::Point> components;     ///< new centre of each component, canvas units
  std::vector<bondgraph::Point> documentPorts;  ///< new position of each document port
  std::vector<std::vector<bondgraph::Point>> bondRoutes;    ///< corner points of each bond
  std::vector<std::vector<bondgraph::Point>> signalRoutes;  ///< corner points of each signal
};

/// The ports of a component as the diagram draws them (declared, fixed or from its library).
using PortLookup = std::function<std::vector<bondgraph::Port>(const bondgraph::Component&)>;

/// Lays `document` out with Graphviz's layered `dot` layout: signal flow runs left to right,
/// power bonds weigh more than signals so they stay short, component footprints (symbol, stubs
/// and labels) keep at least 20 canvas units apart, document ports that bring power or signals
/// in take the leftmost rank and the others the rightmost, and every connection gets the
/// corner points of its routed polyline (none when it is straight). Positions lie on the
/// 10-unit grid, the top-left footprint at (40, 40). Throws std::runtime_error when Graphviz
/// fails (the message says why). Rotation and flip are kept.
Arrangement arrange(const bondgraph::Document& document, const PortLookup& ports);

/// Writes an arrangement into `document` (positions and routes only); throws
/// std::invalid_argument when its sizes do not match the document's lists.
void applyArrangement(const Arrangement& arrangement, bondgraph::Document& document);

}  // namespace bondsim::diagram
