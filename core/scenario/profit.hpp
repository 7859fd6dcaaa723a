// The weather suitability f of eq. (3) and the observation profit rho of eq. (5).
#pragma once

namespace aeos {

/// Eq. (3): 1 when C_n^2 <= C_n,max^2 and delta < delta_max, else 0.
inline int suitability(double cn2, double cloud_fraction, double cn2_max, double delta_max) {
  return (cn2 <= cn2_max && cloud_fraction < delta_max) ? 1 : 0;
}

/// Eq. (5): rho = GSD_nadir / GSD * f, in [0, 1] since GSD >= GSD_nadir.
inline double observation_profit(double gsd_nadir_m, double gsd_m, int f) {
  return f ? gsd_nadir_m / gsd_m : 0.0;
}

}  // namespace aeos
