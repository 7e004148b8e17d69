#include "bondsim/diagram/free_spot.h"

#include <algorithm>
#include <cmath>

namespace bondsim::diagram {

bondgraph::Point freeSpot(const std::vector<Rect>& taken, const Rect& shape,
                          bondgraph::Point wanted, double grid, double gap, int rings) {
  const double step = grid > 0 ? grid : 10.0;
  const bondgraph::Point start = snapToGrid(wanted, step);
  const auto fits = [&](bondgraph::Point p) {
    const Rect r{p.x + shape.left - gap, p.y + shape.top - gap, p.x + shape.right + gap,
                 p.y + shape.bottom + gap};
    return std::none_of(taken.begin(), taken.end(), [&](const Rect& t) { return r.overlaps(t); });
  };
  for (int ring = 0; ring <= rings; ++ring) {
    // the points of this ring, nearest first
    bondgraph::Point best{};
    double bestDistance = INFINITY;
    for (int i = -ring; i <= ring; ++i)
      for (int j = -ring; j <= ring; ++j) {
        if (std::max(std::abs(i), std::abs(j)) != ring) continue;
        const bondgraph::Point p{start.x + i * step, start.y + j * step};
        const double d = std::hypot(p.x - wanted.x, p.y - wanted.y);
        if (d < bestDistance && fits(p)) best = p, bestDistance = d;
      }
    if (bestDistance < INFINITY) return best;
  }
  return start;
}

}  // namespace bondsim::diagram
