// Ground sample distance against the off-nadir angle on a spherical Earth (docs/model.md, "GSD").
// A pixel's footprint grows with the slant range rho (both directions) and, along the look
// direction, with 1 / cos(incidence). "The" GSD of the paper's eq. (5) is the geometric mean of
// the two, i.e. the side of the square with the pixel's ground area.
#pragma once

namespace aeos {

/// Distance satellite-to-ground (km) along a ray off_nadir_deg from nadir (law of cosines).
/// Precondition: the ray meets the Earth, (R+h) sin(off_nadir) <= R.
double slant_range_km(double altitude_km, double off_nadir_deg);

/// Angle (deg) between the ray and the local vertical where it meets the ground:
/// asin((R+h)/R * sin(off_nadir)).
double incidence_angle_deg(double altitude_km, double off_nadir_deg);

/// GSD across the look direction: GSD_nadir * rho / h.
double gsd_cross_look_m(double gsd_nadir_m, double altitude_km, double off_nadir_deg);
/// GSD along the look direction: GSD_nadir * rho / (h cos(incidence)).
double gsd_along_look_m(double gsd_nadir_m, double altitude_km, double off_nadir_deg);
/// The GSD used for profit: sqrt(along * cross).
double gsd_m(double gsd_nadir_m, double altitude_km, double off_nadir_deg);

/// Flat-Earth limit of gsd_m: GSD_nadir / cos(off_nadir)^1.5. For tests and docs.
double gsd_flat_earth_m(double gsd_nadir_m, double off_nadir_deg);

}  // namespace aeos
