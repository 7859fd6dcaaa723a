// The turbulence layer (paper Sec. III): a grid of l_Cn2 cells at h_Cn2, one C_n^2 value per cell,
// independent between cells, a fraction P_Cn2 of them above C_n,max^2.
//
// The values are synthetic (docs/model.md, "Turbulence"): a physical profile such as
// Hufnagel-Valley 5/7 gives ~1e-18 m^-2/3 at 20 km, far below the paper's 5e-15 threshold. Each cell
// is, with probability P_Cn2, log-uniform in (C_max, 10 C_max), else log-uniform in
// (C_max / 100, C_max).
#pragma once
#include <cstdint>

#include "core/weather/strip_frame.hpp"

namespace aeos {

struct TurbulenceParams {
  double altitude_km = 20.0;  ///< h_Cn2 (Table I)
  double cell_km = 10.0;      ///< l_Cn2 (Table I)
  double p_cn2 = 0.2;         ///< P_Cn2, fraction of cells above cn2_max (Table I: 0.2 or 0.4)
  double cn2_max = 5e-15;     ///< C_n,max^2 (m^-2/3, Table I)
  bool operator==(const TurbulenceParams&) const = default;
};

struct TurbulenceField {
  TurbulenceParams params;
  uint64_t seed = 0;
  bool operator==(const TurbulenceField&) const = default;
};

/// C_n^2 (m^-2/3) of cell (ix, iy).
double cn2_of_cell(const TurbulenceField& field, int64_t ix, int64_t iy);

/// Cell of the turbulence grid containing the direction of a point (ECEF km).
CellIndex turbulence_cell_of(const TurbulenceField& field, const StripFrame& frame, const Vec3& p_ecef_km);

/// C_n^2(i, t): the value of the cell that the line of sight from the satellite to the target's
/// centre pierces at the layer's altitude.
double cn2_along_line_of_sight(const TurbulenceField& field, const StripFrame& frame, const Vec3& sat_ecef_km,
                               const Vec3& target_ecef_km);

}  // namespace aeos
