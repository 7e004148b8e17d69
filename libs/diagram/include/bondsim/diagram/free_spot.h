#pragma once

#include <vector>

#include "bondsim/bondgraph/model.h"
#include "bondsim/diagram/geometry.h"

namespace bondsim::diagram {

/// Where a new component goes when the user names no place: the grid point nearest to `wanted`,
/// searched ring by ring (up to `rings` grid steps out), where `shape` (a footprint relative to
/// the component's centre, canvas units) keeps `gap` units from every rectangle of `taken`;
/// `wanted` on the grid when no such point is that near.
bondgraph::Point freeSpot(const std::vector<Rect>& taken, const Rect& shape,
                          bondgraph::Point wanted, double grid = 10.0, double gap = 10.0,
                          int rings = 80);

}  // namespace bondsim::diagram
