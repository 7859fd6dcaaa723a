#include <gtest/gtest.h>

#include "core/geometry/constants.hpp"
#include "core/scenario/scenario.hpp"
#include "core/weather/strip_frame.hpp"

namespace aeos {
namespace {

TEST(StripFrame, RoundTripAndOrigin) {
  const Scenario s;
  const StripFrame f = strip_frame_for(s.orbit, 0.5 * s.observation_period_s);
  EXPECT_NEAR(f.x_ref.cross(f.y_ref).dot(f.pole), 1.0, 1e-12);
  const double r = kEarthRadiusKm + 10.0;
  for (double a : {-5000.0, -12.3, 0.0, 4321.0})
    for (double c : {-900.0, 0.0, 250.0}) {
      const Eigen::Vector2d back = strip_coords_km(f, ecef_from_strip_km(f, a, c, r), r);
      EXPECT_NEAR(back.x(), a, 1e-8);
      EXPECT_NEAR(back.y(), c, 1e-8);
    }
  const Vec3 mid = state_ecef(s.orbit, 0.5 * s.observation_period_s).r_km;
  EXPECT_LT(strip_coords_km(f, mid, r).norm(), 1e-6);
}

TEST(StripFrame, GroundTrackStaysNearTheGridEquator) {
  // Earth rotation bends the track off the mid-period orbit plane by a few hundred km at most.
  const Scenario s;
  const StripFrame f = strip_frame_for(s.orbit, 0.5 * s.observation_period_s);
  for (double t = 0.0; t <= s.observation_period_s; t += 50.0) {
    const Eigen::Vector2d c = strip_coords_km(f, state_ecef(s.orbit, t).r_km, kEarthRadiusKm);
    EXPECT_LT(std::abs(c.y()), 400.0) << t;
  }
}

TEST(StripFrame, PierceLayerLiesOnTheLayerAndOnTheLine) {
  const Vec3 ground(kEarthRadiusKm, 0, 0);
  const Vec3 sat(kEarthRadiusKm + 600.0, 300.0, 100.0);
  const Vec3 p = pierce_layer_ecef(ground, sat, kEarthRadiusKm + 10.0);
  EXPECT_NEAR(p.norm(), kEarthRadiusKm + 10.0, 1e-9);
  EXPECT_NEAR((p - ground).normalized().dot((sat - ground).normalized()), 1.0, 1e-12);
}

}  // namespace
}  // namespace aeos
