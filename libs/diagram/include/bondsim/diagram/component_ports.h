#pragma once

#include <string>
#include <vector>

#include "bondsim/bondgraph/library.h"
#include "bondsim/bondgraph/model.h"

namespace bondsim::diagram {

/// A component's ports: declared on it, fixed by its kind (placed on their sides, plus the
/// modulating signal inputs it declares) or those of its library definition, which is looked
/// up in `library` for a reference made in `file`; empty when the library has no definition.
std::vector<bondgraph::Port> componentPorts(const bondgraph::Component& component,
                                            const bondgraph::Library& library,
                                            const std::string& file);

}  // namespace bondsim::diagram
