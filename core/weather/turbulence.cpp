#include "core/weather/turbulence.hpp"

#include <cmath>

#include "core/geometry/constants.hpp"
#include "core/weather/hash.hpp"

namespace aeos {

double cn2_of_cell(const TurbulenceField& field, int64_t ix, int64_t iy) {
  const double u_class = uniform_open01(hash_cell(field.seed, ix, iy, 0));
  const double u_value = uniform_open01(hash_cell(field.seed, ix, iy, 1));
  const double decades = u_class < field.params.p_cn2 ? u_value : -2.0 * u_value;
  return field.params.cn2_max * std::pow(10.0, decades);
}

CellIndex turbulence_cell_of(const TurbulenceField& field, const StripFrame& frame, const Vec3& p_ecef_km) {
  const double radius = kEarthRadiusKm + field.params.altitude_km;
  const Eigen::Vector2d c = strip_coords_km(frame, p_ecef_km, radius) / field.params.cell_km;
  return {static_cast<int64_t>(std::floor(c.x())), static_cast<int64_t>(std::floor(c.y()))};
}

double cn2_along_line_of_sight(const TurbulenceField& field, const StripFrame& frame, const Vec3& sat_ecef_km,
                               const Vec3& target_ecef_km) {
  const double radius = kEarthRadiusKm + field.params.altitude_km;
  const CellIndex c = turbulence_cell_of(field, frame, pierce_layer_ecef(target_ecef_km, sat_ecef_km, radius));
  return cn2_of_cell(field, c.ix, c.iy);
}

}  // namespace aeos
