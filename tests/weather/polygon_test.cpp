#include <gtest/gtest.h>

#include <cmath>

#include "core/weather/polygon.hpp"

namespace aeos {
namespace {

TEST(Polygon, AreaOfSquaresAndOrientation) {
  const std::array<Vec2, 4> ccw = {Vec2(0, 0), Vec2(2, 0), Vec2(2, 2), Vec2(0, 2)};
  EXPECT_DOUBLE_EQ(polygon_area(ccw.data(), 4), 4.0);
  const std::array<Vec2, 4> cw = {Vec2(0, 0), Vec2(0, 2), Vec2(2, 2), Vec2(2, 0)};
  EXPECT_DOUBLE_EQ(polygon_area(cw.data(), 4), -4.0);
}

TEST(Polygon, ClipAgainstRectangle) {
  const std::array<Vec2, 4> sq = {Vec2(0, 0), Vec2(2, 0), Vec2(2, 2), Vec2(0, 2)};
  EXPECT_DOUBLE_EQ(quad_rect_overlap_area(sq, 1, 1, 3, 3), 1.0);
  EXPECT_DOUBLE_EQ(quad_rect_overlap_area(sq, -1, -1, 3, 3), 4.0);
  EXPECT_DOUBLE_EQ(quad_rect_overlap_area(sq, 5, 5, 6, 6), 0.0);
  // A diamond of half-diagonal 1 around (1, 1): the unit cell [1,2]x[1,2] holds a quarter of it.
  const std::array<Vec2, 4> diamond = {Vec2(1, 0), Vec2(2, 1), Vec2(1, 2), Vec2(0, 1)};
  EXPECT_NEAR(quad_rect_overlap_area(diamond, 1, 1, 2, 2), 0.5, 1e-15);
}

TEST(Polygon, OverlapsWithAllCellsSumToTheArea) {
  const std::array<Vec2, 4> quad = {Vec2(0.3, 0.2), Vec2(3.7, 0.9), Vec2(3.1, 3.3), Vec2(0.1, 2.6)};
  double sum = 0.0;
  for (int i = -1; i < 5; ++i)
    for (int j = -1; j < 5; ++j) sum += quad_rect_overlap_area(quad, i, j, i + 1, j + 1);
  EXPECT_NEAR(sum, std::abs(polygon_area(quad.data(), 4)), 1e-12);
}

}  // namespace
}  // namespace aeos
