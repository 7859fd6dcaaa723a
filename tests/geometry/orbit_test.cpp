#include <gtest/gtest.h>

#include <cmath>

#include "core/geometry/constants.hpp"
#include "core/geometry/orbit.hpp"

namespace aeos {
namespace {

TEST(Orbit, RadiusPeriodAndSpeedOfA600kmOrbit) {
  EXPECT_DOUBLE_EQ(orbit_radius_km(600.0), 6971.0088);
  // 2 pi sqrt(a^3 / mu) with a = 6971.0088 km, mu = 398600.4418 km^3/s^2.
  EXPECT_NEAR(orbit_period_s(600.0), 5792.345, 1e-3);
  EXPECT_NEAR(ground_speed_km_s(600.0), 6.9110, 1e-3);
}

TEST(Orbit, CircularStateHasConstantRadiusAndPerpendicularVelocity) {
  const CircularOrbit o{600.0, 98.6, 37.0, 12.0};
  const double v_circ = std::sqrt(kEarthMuKm3PerS2 / orbit_radius_km(600.0));
  for (double t = 0.0; t < 6000.0; t += 123.4) {
    const OrbitState s = state_eci(o, t);
    EXPECT_NEAR(s.r_km.norm(), orbit_radius_km(600.0), 1e-9);
    EXPECT_NEAR(s.v_km_s.norm(), v_circ, 1e-12);
    EXPECT_NEAR(s.r_km.dot(s.v_km_s), 0.0, 1e-8);
  }
}

TEST(Orbit, VelocityIsTheDerivativeOfPositionInBothFrames) {
  const CircularOrbit o{600.0, 98.6, 15.0, -50.0};
  const double t = 700.0, h = 1e-3;
  const Vec3 d_eci = (state_eci(o, t + h).r_km - state_eci(o, t - h).r_km) / (2 * h);
  const Vec3 d_ecef = (state_ecef(o, t + h).r_km - state_ecef(o, t - h).r_km) / (2 * h);
  EXPECT_LT((d_eci - state_eci(o, t).v_km_s).norm(), 1e-6);
  EXPECT_LT((d_ecef - state_ecef(o, t).v_km_s).norm(), 1e-6);
}

TEST(Orbit, StartsAtTheNodeAndPeaksAtTheSupplementOfTheInclination) {
  const CircularOrbit o{600.0, 98.6, 0.0, 0.0};
  const OrbitState s0 = state_eci(o, 0.0);
  EXPECT_NEAR(s0.r_km.normalized().x(), 1.0, 1e-15);
  // Quarter of an orbit later the argument of latitude is 90 deg: latitude = 180 - i in ECI.
  const OrbitState q = state_eci(o, 0.25 * orbit_period_s(600.0));
  EXPECT_NEAR(latlon_from_ecef(q.r_km).lat_deg, 81.4, 1e-9);
  EXPECT_NEAR(subsatellite_point(o, 0.25 * orbit_period_s(600.0)).lat_deg, 81.4, 1e-9);
}

TEST(Orbit, EcefRotatesWestwardAgainstEci) {
  const CircularOrbit o{600.0, 0.0, 0.0, 0.0};  // equatorial, prograde
  // After dt the satellite has moved n*dt east in ECI, the Earth omega*dt.
  const double dt = 100.0;
  const LatLon p = subsatellite_point(o, dt);
  EXPECT_NEAR(p.lat_deg, 0.0, 1e-12);
  EXPECT_NEAR(p.lon_deg, rad_to_deg((mean_motion_rad_s(600.0) - kEarthRotationRadPerS) * dt), 1e-9);
}

TEST(Frames, LatLonRoundTripAndOrthonormalEnu) {
  for (double lat = -89.0; lat <= 89.0; lat += 17.8) {
    for (double lon = -179.0; lon <= 180.0; lon += 31.3) {
      const LatLon p{lat, lon};
      const LatLon q = latlon_from_ecef(ecef_from_latlon_km(p, kEarthRadiusKm));
      EXPECT_NEAR(q.lat_deg, lat, 1e-12);
      EXPECT_NEAR(q.lon_deg, lon, 1e-12);
      const EnuAxes a = enu_axes_ecef(p);
      EXPECT_NEAR(a.east.dot(a.north), 0.0, 1e-15);
      EXPECT_NEAR(a.east.cross(a.north).dot(a.up), 1.0, 1e-15);
      EXPECT_GE(a.north.z(), 0.0);
    }
  }
}

TEST(Orbit, GroundTrackIncludesBothEnds) {
  const CircularOrbit o;
  const auto track = ground_track(o, 0.0, 95.0, 10.0);
  ASSERT_EQ(track.size(), 11u);
  EXPECT_EQ(track.back(), subsatellite_point(o, 95.0));
  EXPECT_TRUE(ground_track(o, 0.0, 10.0, 0.0).empty());
}

}  // namespace
}  // namespace aeos
