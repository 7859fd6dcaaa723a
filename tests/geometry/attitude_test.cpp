#include <gtest/gtest.h>

#include <cmath>

#include "core/geometry/attitude.hpp"
#include "core/geometry/constants.hpp"
#include "core/geometry/visibility.hpp"

namespace aeos {
namespace {

// Where a boresight with the given roll and pitch meets the Earth, in ECI.
Vec3 ground_point_eci(const OrbitState& s, double roll_deg, double pitch_deg) {
  const OrbitalFrame o = orbital_frame(s);
  const Vec3 b = boresight_orbital(roll_deg, pitch_deg);
  const Vec3 d = b.x() * o.x + b.y() * o.y + b.z() * o.z;
  const double pd = s.r_km.dot(d);
  const double tau = -pd - std::sqrt(pd * pd - s.r_km.squaredNorm() + kEarthRadiusKm * kEarthRadiusKm);
  return s.r_km + tau * d;
}

TEST(Attitude, OrbitalFrameIsRightHandedWithZToNadir) {
  const OrbitState s = state_eci(CircularOrbit{}, 321.0);
  const OrbitalFrame o = orbital_frame(s);
  EXPECT_NEAR(o.z.dot(-s.r_km.normalized()), 1.0, 1e-15);
  EXPECT_NEAR(o.x.dot(s.v_km_s.normalized()), 1.0, 1e-12);
  EXPECT_NEAR(o.x.cross(o.y).dot(o.z), 1.0, 1e-12);
}

TEST(Attitude, BoresightAndOffNadirAngle) {
  EXPECT_LT((boresight_orbital(0, 0) - Vec3(0, 0, 1)).norm(), 1e-15);
  EXPECT_NEAR(off_nadir_deg_from_roll_pitch(30.0, 0.0), 30.0, 1e-12);
  EXPECT_NEAR(off_nadir_deg_from_roll_pitch(0.0, -20.0), 20.0, 1e-12);
  EXPECT_NEAR(off_nadir_deg_from_roll_pitch(30.0, 40.0),
              rad_to_deg(std::acos(std::cos(deg_to_rad(30.0)) * std::cos(deg_to_rad(40.0)))), 1e-12);
  // Positive roll tilts the boresight to -y (towards the orbit normal), positive pitch forward.
  EXPECT_LT(boresight_orbital(10.0, 0.0).y(), 0.0);
  EXPECT_GT(boresight_orbital(0.0, 10.0).x(), 0.0);
}

TEST(Attitude, LookAtRecoversRollAndPitchThatPointedAtAGroundPoint) {
  const OrbitState s = state_eci(CircularOrbit{}, 1000.0);
  for (double roll : {-40.0, -12.5, 0.0, 7.0, 33.0}) {
    for (double pitch : {-35.0, -3.0, 0.0, 21.0}) {
      const Vec3 p = ground_point_eci(s, roll, pitch);
      const Vec3 north = Vec3(0, 0, 1) - p.normalized().z() * p.normalized();
      const LookGeometry g = look_at(s, p, north.normalized());
      EXPECT_NEAR(g.attitude.roll_deg, roll, 1e-9);
      EXPECT_NEAR(g.attitude.pitch_deg, pitch, 1e-9);
      EXPECT_NEAR(g.off_nadir_deg, off_nadir_deg_from_roll_pitch(roll, pitch), 1e-9);
      EXPECT_GT(g.elevation_deg, 0.0);
      EXPECT_LE(std::abs(g.attitude.yaw_deg), 45.0);
    }
  }
}

TEST(Attitude, YawAtNadirOnTheEquatorIsTheTracksTiltFromNorth) {
  // Ascending node of a 98.6 deg orbit: the inertial velocity points 8.6 deg west of north, so the
  // image rows (along x) must turn 8.6 deg to lie along the north edge of the target.
  const CircularOrbit o{600.0, 98.6, 0.0, 0.0};
  const OrbitState s = state_eci(o, 0.0);
  const Vec3 p = s.r_km.normalized() * kEarthRadiusKm;
  const LookGeometry g = look_at(s, p, Vec3(0, 0, 1));
  EXPECT_NEAR(g.attitude.roll_deg, 0.0, 1e-12);
  EXPECT_NEAR(g.attitude.pitch_deg, 0.0, 1e-12);
  EXPECT_NEAR(std::abs(g.attitude.yaw_deg), 8.6, 1e-9);
  EXPECT_NEAR(g.elevation_deg, 90.0, 1e-9);
  EXPECT_NEAR(g.slant_range_km, 600.0, 1e-9);
}

TEST(Attitude, YawIsReducedToTheSmallestEquivalentRotationOfTheSquare) {
  // Polar orbit (i = 90) at the node: velocity due north, yaw 0; rotate "north" by 80 deg about
  // the boresight and the square's symmetry brings the yaw back to -10 (or +10) deg.
  const CircularOrbit o{600.0, 90.0, 0.0, 0.0};
  const OrbitState s = state_eci(o, 0.0);
  const Vec3 p = s.r_km.normalized() * kEarthRadiusKm;
  EXPECT_NEAR(look_at(s, p, Vec3(0, 0, 1)).attitude.yaw_deg, 0.0, 1e-9);
  const double a = deg_to_rad(80.0);
  const Vec3 tilted = std::cos(a) * Vec3(0, 0, 1) + std::sin(a) * Vec3(0, 1, 0);
  EXPECT_NEAR(std::abs(look_at(s, p, tilted).attitude.yaw_deg), 10.0, 1e-9);
}

}  // namespace
}  // namespace aeos
