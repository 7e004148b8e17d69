// where a part goes when the user names no place: the nearest free grid point
#include <gtest/gtest.h>

#include "bondsim/diagram/free_spot.h"

namespace bondsim::diagram {
namespace {

TEST(DiagramFreeSpot, AnEmptyCanvasTakesTheWantedPointOnTheGrid) {
  const bondgraph::Point p = freeSpot({}, {-20, -15, 20, 15}, {103, 96});
  EXPECT_EQ(p, (bondgraph::Point{100, 100}));
}

TEST(DiagramFreeSpot, ATakenPlaceMovesThePartToTheNearestFreeOne) {
  const Rect shape{-20, -15, 20, 15};
  std::vector<Rect> taken{{80, 85, 120, 115}};  // a part at (100, 100)
  const bondgraph::Point p = freeSpot(taken, shape, {100, 100});
  const Rect placed{p.x + shape.left, p.y + shape.top, p.x + shape.right, p.y + shape.bottom};
  EXPECT_FALSE(placed.overlaps({70, 75, 130, 125}));  // 10 units of room kept
  // the nearest: straight above or below (30 + 10 + 15 ... = 40 units), not farther
  EXPECT_EQ(p.x, 100);
  EXPECT_EQ(std::abs(p.y - 100), 40);
  // five parts placed one after another never overlap
  for (int i = 0; i < 5; ++i) {
    const bondgraph::Point q = freeSpot(taken, shape, {100, 100});
    const Rect r{q.x + shape.left, q.y + shape.top, q.x + shape.right, q.y + shape.bottom};
    for (const Rect& t : taken) EXPECT_FALSE(r.overlaps(t)) << "part " << i;
    taken.push_back(r);
  }
}

TEST(DiagramFreeSpot, WithNoRoomNearbyTheWantedPointIsKept) {
  const std::vector<Rect> taken{{-1000, -1000, 1000, 1000}};
  EXPECT_EQ(freeSpot(taken, {-20, -15, 20, 15}, {12, 18}, 10, 10, 5), (bondgraph::Point{10, 20}));
}

}  // namespace
}  // namespace bondsim::diagram
