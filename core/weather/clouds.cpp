#include "core/weather/clouds.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/geometry/constants.hpp"
#include "core/weather/hash.hpp"
#include "core/weather/normal.hpp"
#include "core/weather/polygon.hpp"

namespace aeos {

CloudField make_cloud_field(const CloudParams& params, uint64_t seed) {
  CloudField f{params, seed, 0.0};
  if (params.p_clouds <= 0.0) {
    f.threshold = std::numeric_limits<double>::infinity();
  } else if (params.p_clouds >= 1.0) {
    f.threshold = -std::numeric_limits<double>::infinity();
  } else {
    f.threshold = normal_quantile(1.0 - params.p_clouds);
  }
  return f;
}

namespace {

double smoothstep(double t) { return t * t * (3.0 - 2.0 * t); }

// Value noise at (x, y) (cell units) on a lattice of the given spacing, divided by the standard
// deviation of the weighted sum so the result is N(0, 1) wherever it is taken.
double octave(uint64_t seed, uint64_t stream, double x, double y, double spacing) {
  const double gx = x / spacing, gy = y / spacing;
  const double fx0 = std::floor(gx), fy0 = std::floor(gy);
  const auto i0 = static_cast<int64_t>(fx0), j0 = static_cast<int64_t>(fy0);
  const double sx = smoothstep(gx - fx0), sy = smoothstep(gy - fy0);
  const double w[4] = {(1 - sx) * (1 - sy), sx * (1 - sy), (1 - sx) * sy, sx * sy};
  const double g[4] = {gaussian_cell(seed, i0, j0, stream), gaussian_cell(seed, i0 + 1, j0, stream),
                       gaussian_cell(seed, i0, j0 + 1, stream), gaussian_cell(seed, i0 + 1, j0 + 1, stream)};
  double sum = 0.0, norm2 = 0.0;
  for (int k = 0; k < 4; ++k) sum += w[k] * g[k], norm2 += w[k] * w[k];
  return sum / std::sqrt(norm2);
}

}  // namespace

double cloud_field_value(const CloudField& field, int64_t ix, int64_t iy) {
  const double spacing = field.params.cluster_km / field.params.cell_km;
  const double x = static_cast<double>(ix) + 0.5, y = static_cast<double>(iy) + 0.5;
  // A coarse octave sets the clouds, a finer one at half weight roughens their edges.
  const double z = octave(field.seed, 0, x, y, spacing) + 0.5 * octave(field.seed, 1, x, y, 0.5 * spacing);
  return z / std::sqrt(1.25);
}

bool is_cloudy(const CloudField& field, int64_t ix, int64_t iy) {
  if (field.threshold == std::numeric_limits<double>::infinity()) return false;
  if (field.threshold == -std::numeric_limits<double>::infinity()) return true;
  return cloud_field_value(field, ix, iy) > field.threshold;
}

CellIndex cloud_cell_of(const CloudField& field, const StripFrame& frame, const Vec3& p_ecef_km) {
  const double radius = kEarthRadiusKm + field.params.altitude_km;
  const Eigen::Vector2d c = strip_coords_km(frame, p_ecef_km, radius) / field.params.cell_km;
  return {static_cast<int64_t>(std::floor(c.x())), static_cast<int64_t>(std::floor(c.y()))};
}

double cloud_fraction_seen(const CloudField& field, const StripFrame& frame, const Vec3& sat_ecef_km,
                           const std::array<Vec3, 4>& target_corners_ecef_km) {
  if (field.threshold == std::numeric_limits<double>::infinity()) return 0.0;
  if (field.threshold == -std::numeric_limits<double>::infinity()) return 1.0;
  const double radius = kEarthRadiusKm + field.params.altitude_km;
  std::array<Vec2, 4> quad;
  for (int k = 0; k < 4; ++k) {
    const Vec3 p = pierce_layer_ecef(target_corners_ecef_km[k], sat_ecef_km, radius);
    quad[k] = strip_coords_km(frame, p, radius) / field.params.cell_km;
  }
  const double total = std::abs(polygon_area(quad.data(), 4));
  if (!(total > 0.0)) return 0.0;
  double x_lo = quad[0].x(), x_hi = x_lo, y_lo = quad[0].y(), y_hi = y_lo;
  for (const Vec2& q : quad) {
    x_lo = std::min(x_lo, q.x()), x_hi = std::max(x_hi, q.x());
    y_lo = std::min(y_lo, q.y()), y_hi = std::max(y_hi, q.y());
  }
  double covered = 0.0;
  for (auto ix = static_cast<int64_t>(std::floor(x_lo)); ix <= static_cast<int64_t>(std::floor(x_hi)); ++ix) {
    for (auto iy = static_cast<int64_t>(std::floor(y_lo)); iy <= static_cast<int64_t>(std::floor(y_hi)); ++iy) {
      if (!is_cloudy(field, ix, iy)) continue;
      covered += quad_rect_overlap_area(quad, static_cast<double>(ix), static_cast<double>(iy),
                                        static_cast<double>(ix + 1), static_cast<double>(iy + 1));
    }
  }
  return std::clamp(covered / total, 0.0, 1.0);
}

std::vector<std::vector<CellIndex>> cloud_clusters(const CloudField& field, int64_t ix0, int64_t iy0, int64_t ix1,
                                                   int64_t iy1) {
  std::vector<std::vector<CellIndex>> clusters;
  if (ix1 < ix0 || iy1 < iy0) return clusters;
  const int64_t w = ix1 - ix0 + 1, h = iy1 - iy0 + 1;
  // 0 = clear, 1 = cloudy and not yet labelled, 2 = labelled.
  std::vector<uint8_t> state(static_cast<size_t>(w * h), 0);
  for (int64_t j = 0; j < h; ++j)
    for (int64_t i = 0; i < w; ++i) state[static_cast<size_t>(j * w + i)] = is_cloudy(field, ix0 + i, iy0 + j);
  std::vector<int64_t> stack;
  for (int64_t start = 0; start < w * h; ++start) {
    if (state[static_cast<size_t>(start)] != 1) continue;
    std::vector<CellIndex> cells;
    state[static_cast<size_t>(start)] = 2;
    stack.push_back(start);
    while (!stack.empty()) {
      const int64_t k = stack.back();
      stack.pop_back();
      const int64_t i = k % w, j = k / w;
      cells.push_back({ix0 + i, iy0 + j});
      const int64_t nb[4][2] = {{i - 1, j}, {i + 1, j}, {i, j - 1}, {i, j + 1}};
      for (const auto& n : nb) {
        if (n[0] < 0 || n[0] >= w || n[1] < 0 || n[1] >= h) continue;
        const int64_t q = n[1] * w + n[0];
        if (state[static_cast<size_t>(q)] == 1) state[static_cast<size_t>(q)] = 2, stack.push_back(q);
      }
    }
    std::sort(cells.begin(), cells.end(), [](const CellIndex& a, const CellIndex& b) {
      return a.iy != b.iy ? a.iy < b.iy : a.ix < b.ix;
    });
    clusters.push_back(std::move(cells));
  }
  return clusters;
}

}  // namespace aeos
