// The coastline asset (Natural Earth 1:50m land, via world-atlas 2.0.2 TopoJSON) decoded into
// polylines, and a land/sea raster of it for filling land in any projection.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "core/geometry/frames.hpp"

namespace aeos::render {

struct Coastlines {
  /// Every TopoJSON arc once (shared borders are not repeated), as lon/lat points.
  std::vector<std::vector<LatLon>> arcs;
  /// Closed land rings (outer boundaries and holes), as lon/lat points; the first point is not
  /// repeated at the end.
  std::vector<std::vector<LatLon>> rings;
};

/// Decoded once on first use (about 20 ms), then shared. Throws OutputError if the embedded asset
/// is malformed (a build problem, not a user one).
const Coastlines& coastlines();

/// An equirectangular land mask: cell (col, row) covers lon -180 + col*res .. and lat 90 - row*res.
struct LandMask {
  int width = 0, height = 0;
  double res_deg = 0.0;
  std::vector<uint8_t> land;  ///< 1 = land
  bool at(const LatLon& p) const;
};

/// The land mask at 0.05 deg (7200 x 3600), built once on first use by an even-odd scanline fill
/// of the rings (about 0.1 s).
const LandMask& land_mask();

/// Even-odd scanline fill of closed rings given in (x, y) coordinates onto a w x h grid whose cell
/// (col, row) has its centre at (x0 + (col + 0.5) * dx, y0 + (row + 0.5) * dy) (dy may be < 0).
/// With wrap_x, columns outside [0, w) wrap around (a longitude grid).
std::vector<uint8_t> fill_rings(const std::vector<std::vector<std::array<double, 2>>>& rings, int w, int h, double x0,
                                double dx, double y0, double dy, bool wrap_x = false);

}  // namespace aeos::render
