// Exact area of a convex polygon inside an axis-aligned unit cell: how much of a target's
// projected footprint falls in each cloud cell.
#pragma once
#include <Eigen/Core>
#include <array>

namespace aeos {

using Vec2 = Eigen::Vector2d;

/// Signed area (shoelace) of a polygon; positive when counter-clockwise.
double polygon_area(const Vec2* pts, int count);

/// Area of the intersection of a convex quadrilateral with the rectangle [x0,x1] x [y0,y1]
/// (Sutherland-Hodgman clipping). Works for either orientation of the quad.
double quad_rect_overlap_area(const std::array<Vec2, 4>& quad, double x0, double y0, double x1, double y1);

}  // namespace aeos
