// The cloud layer (paper Sec. III): a grid of l_clouds cells at h_clouds, a fraction P_clouds of
// them cloudy, cloudy cells forming clusters of adjacent cells (one cluster = one cloud).
//
// How clusters are grown and P_clouds met (docs/model.md, "Clouds"): each cell carries the value of
// a smooth Gaussian random field z (two octaves of value noise on a lattice of spacing
// cluster_km, normalised so z ~ N(0,1) exactly at every cell); a cell is cloudy when
// z > Phi^-1(1 - P_clouds). Every cell is therefore cloudy with probability exactly P_clouds, and
// because neighbouring cells share lattice values, cloudy cells come in connected clumps whose
// size is set by cluster_km. The field is evaluated on demand, so the grid has no edge.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "core/weather/strip_frame.hpp"

namespace aeos {

struct CloudParams {
  double altitude_km = 10.0;   ///< h_clouds (Table I)
  double cell_km = 2.0;        ///< l_clouds (Table I)
  double p_clouds = 0.4;       ///< P_clouds, fraction of cloudy cells (Table I: 0.4 or 0.6)
  double cluster_km = 20.0;    ///< lattice spacing of the field: typical cloud diameter
  bool operator==(const CloudParams&) const = default;
};

struct CloudField {
  CloudParams params;
  uint64_t seed = 0;
  double threshold = 0.0;  ///< Phi^-1(1 - p_clouds); +inf when p = 0, -inf when p = 1
  bool operator==(const CloudField&) const = default;
};

/// Field with the threshold that makes each cell cloudy with probability p_clouds.
CloudField make_cloud_field(const CloudParams& params, uint64_t seed);

/// The N(0,1) field value of a cell.
double cloud_field_value(const CloudField& field, int64_t ix, int64_t iy);

/// Whether cell (ix, iy) of the cloud grid is cloudy.
bool is_cloudy(const CloudField& field, int64_t ix, int64_t iy);

/// Cell of the cloud grid containing the direction of a point (ECEF km).
CellIndex cloud_cell_of(const CloudField& field, const StripFrame& frame, const Vec3& p_ecef_km);

/// delta(i, t): fraction of the target square (corners on the ground, ECEF km) hidden by cloudy
/// cells as seen from the satellite at sat_ecef_km. Each corner's line of sight is intersected with
/// the cloud layer; the resulting quadrilateral is clipped exactly against the cloudy cells.
double cloud_fraction_seen(const CloudField& field, const StripFrame& frame, const Vec3& sat_ecef_km,
                           const std::array<Vec3, 4>& target_corners_ecef_km);

/// The clouds (connected groups of 4-adjacent cloudy cells) within the cell range
/// [ix0, ix1] x [iy0, iy1]: each entry lists its cells. Clusters touching the range's border are
/// cut there. For drawing and statistics; the range must be at most a few million cells.
std::vector<std::vector<CellIndex>> cloud_clusters(const CloudField& field, int64_t ix0, int64_t iy0, int64_t ix1,
                                                   int64_t iy1);

}  // namespace aeos
