// the modeller's names for the diagram geometry of libs/diagram
#pragma once

#include "bondsim/diagram/geometry.h"

namespace bondsim::modeller {

using diagram::applyPlacement;
using diagram::documentPortOutward;
using diagram::PortAnchor;
using diagram::portAnchor;
using diagram::snapToGrid;
using diagram::SymbolSize;
using diagram::symbolSize;

}  // namespace bondsim::modeller
