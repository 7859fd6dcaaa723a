#include "core/weather/polygon.hpp"

#include <cmath>

namespace aeos {

double polygon_area(const Vec2* pts, int count) {
  double twice = 0.0;
  for (int i = 0; i < count; ++i) {
    const Vec2& a = pts[i];
    const Vec2& b = pts[(i + 1) % count];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * twice;
}

namespace {

// A convex quad clipped by four half-planes has at most 8 vertices.
struct Poly {
  std::array<Vec2, 12> v;
  int n = 0;
};

// Keeps the part of `in` where sign * (coordinate axis of p - bound) >= 0.
Poly clip(const Poly& in, int axis, double bound, double sign) {
  Poly out;
  for (int i = 0; i < in.n; ++i) {
    const Vec2& a = in.v[i];
    const Vec2& b = in.v[(i + 1) % in.n];
    const double da = sign * (a[axis] - bound), db = sign * (b[axis] - bound);
    if (da >= 0.0) out.v[out.n++] = a;
    if ((da >= 0.0) != (db >= 0.0)) out.v[out.n++] = a + (b - a) * (da / (da - db));
  }
  return out;
}

}  // namespace

double quad_rect_overlap_area(const std::array<Vec2, 4>& quad, double x0, double y0, double x1, double y1) {
  Poly p;
  for (const Vec2& q : quad) p.v[p.n++] = q;
  p = clip(p, 0, x0, +1.0);
  if (p.n) p = clip(p, 0, x1, -1.0);
  if (p.n) p = clip(p, 1, y0, +1.0);
  if (p.n) p = clip(p, 1, y1, -1.0);
  return p.n < 3 ? 0.0 : std::abs(polygon_area(p.v.data(), p.n));
}

}  // namespace aeos
