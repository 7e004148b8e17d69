// a port declaration for the diagram tests
#pragma once

#include <string>

#include "bondsim/bondgraph/model.h"

namespace bondsim::diagram::testing {

/// A scalar port `name` of `kind` and `direction` on `side` at `offset` (0-1).
inline bondgraph::Port port(const std::string& name, bondgraph::PortKind kind,
                            bondgraph::PowerDirection direction, const std::string& side = "left",
                            double offset = 0.5) {
  bondgraph::Port p;
  p.spec = {name, kind, direction, 1};
  p.side = side;
  p.offset = offset;
  return p;
}

}  // namespace bondsim::diagram::testing
