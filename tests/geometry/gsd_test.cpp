#include <gtest/gtest.h>

#include <cmath>

#include "core/geometry/constants.hpp"
#include "core/geometry/gsd.hpp"

namespace aeos {
namespace {

TEST(Gsd, NadirValues) {
  EXPECT_DOUBLE_EQ(slant_range_km(600.0, 0.0), 600.0);
  EXPECT_DOUBLE_EQ(incidence_angle_deg(600.0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(gsd_m(0.5, 600.0, 0.0), 0.5);
  EXPECT_DOUBLE_EQ(gsd_along_look_m(0.5, 600.0, 0.0), 0.5);
  EXPECT_DOUBLE_EQ(gsd_cross_look_m(0.5, 600.0, 0.0), 0.5);
}

TEST(Gsd, SlantRangeByLawOfCosines) {
  // At 45 deg off nadir: incidence asin(6971.0088/6371.0088 sin 45) = 50.687 deg, central angle
  // 5.687 deg, and rho^2 = a^2 + R^2 - 2 a R cos(central).
  const double a = kEarthRadiusKm + 600.0, r = kEarthRadiusKm;
  const double inc = incidence_angle_deg(600.0, 45.0);
  EXPECT_NEAR(inc, 50.6873, 1e-3);
  const double central = deg_to_rad(inc - 45.0);
  EXPECT_NEAR(slant_range_km(600.0, 45.0), std::sqrt(a * a + r * r - 2 * a * r * std::cos(central)), 1e-9);
}

TEST(Gsd, SphericalFactorsAt30And45Degrees) {
  // Factors computed independently (docs/model.md): 1.40 / 1.17 at 30 deg, 2.35 / 1.49 at 45 deg.
  EXPECT_NEAR(gsd_along_look_m(1.0, 600.0, 30.0), 1.40, 0.01);
  EXPECT_NEAR(gsd_cross_look_m(1.0, 600.0, 30.0), 1.17, 0.01);
  EXPECT_NEAR(gsd_along_look_m(1.0, 600.0, 45.0), 2.35, 0.01);
  EXPECT_NEAR(gsd_cross_look_m(1.0, 600.0, 45.0), 1.49, 0.01);
  EXPECT_NEAR(gsd_m(0.5, 600.0, 45.0), 0.5 * std::sqrt(2.35 * 1.49), 0.01);
}

TEST(Gsd, GrowsMonotonicallyWithOffNadirAngle) {
  double prev = gsd_m(0.5, 600.0, 0.0);
  for (double g = 0.1; g <= 60.0; g += 0.1) {
    const double v = gsd_m(0.5, 600.0, g);
    EXPECT_GT(v, prev) << g;
    prev = v;
  }
}

TEST(Gsd, TendsToTheFlatEarthFormAtSmallAngles) {
  // The relative gap scales with (h/R) * gamma^2: it shrinks by ~100x per 10x smaller angle.
  double prev_gap = 1.0;
  for (double g : {10.0, 3.0, 1.0, 0.3, 0.1}) {
    const double gap = std::abs(gsd_m(0.5, 600.0, g) / gsd_flat_earth_m(0.5, g) - 1.0);
    EXPECT_LT(gap, prev_gap);
    EXPECT_LT(gap, 0.5 * deg_to_rad(g) * deg_to_rad(g)) << g;
    prev_gap = gap;
  }
  EXPECT_LT(prev_gap, 1e-6);
}

}  // namespace
}  // namespace aeos
