#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "core/geometry/constants.hpp"
#include "core/geometry/gsd.hpp"
#include "core/geometry/target.hpp"
#include "core/scenario/instance.hpp"
#include "core/weather/clouds.hpp"
#include "core/weather/normal.hpp"

namespace aeos {
namespace {

CloudField field_with(double p, uint64_t seed = 7) {
  CloudParams c;
  c.p_clouds = p;
  return make_cloud_field(c, seed);
}

double cloudy_share(const CloudField& f, int64_t side) {
  int64_t n = 0;
  for (int64_t i = 0; i < side; ++i)
    for (int64_t j = 0; j < side; ++j) n += is_cloudy(f, i - side / 2, j + 12345);
  return static_cast<double>(n) / static_cast<double>(side * side);
}

TEST(Normal, QuantileInvertsTheCdf) {
  EXPECT_NEAR(normal_quantile(0.5), 0.0, 1e-11);
  EXPECT_NEAR(normal_quantile(0.975), 1.959963985, 1e-8);
  EXPECT_NEAR(normal_cdf(normal_quantile(0.123)), 0.123, 1e-12);
}

TEST(Clouds, FractionOfCloudyCellsMeetsPClouds) {
  for (double p : {0.1, 0.4, 0.6, 0.9}) EXPECT_NEAR(cloudy_share(field_with(p), 1500), p, 0.02) << p;
}

TEST(Clouds, NoCloudsAndFullDeckAreExact) {
  EXPECT_EQ(cloudy_share(field_with(0.0), 300), 0.0);
  EXPECT_EQ(cloudy_share(field_with(1.0), 300), 1.0);
}

TEST(Clouds, CloudyCellsFormClustersOfAdjacentCells) {
  const CloudField f = field_with(0.4);
  // Independent cells would give P(neighbour cloudy | cloudy) = 0.4; the field clumps them.
  int64_t cloudy = 0, both = 0;
  for (int64_t i = 0; i < 800; ++i)
    for (int64_t j = 0; j < 800; ++j)
      if (is_cloudy(f, i, j)) ++cloudy, both += is_cloudy(f, i + 1, j);
  EXPECT_GT(static_cast<double>(both) / static_cast<double>(cloudy), 0.7);

  const auto clusters = cloud_clusters(f, 0, 0, 199, 199);
  size_t cells = 0;
  for (const auto& c : clusters) {
    cells += c.size();
    // Every cluster is 4-connected: each cell but a lone one has a cloudy 4-neighbour in it.
    std::set<std::pair<int64_t, int64_t>> in;
    for (const CellIndex& k : c) in.insert({k.ix, k.iy});
    for (const CellIndex& k : c) {
      if (c.size() == 1) break;
      const bool linked = in.count({k.ix + 1, k.iy}) || in.count({k.ix - 1, k.iy}) || in.count({k.ix, k.iy + 1}) ||
                          in.count({k.ix, k.iy - 1});
      EXPECT_TRUE(linked);
    }
  }
  int64_t direct = 0;
  for (int64_t i = 0; i < 200; ++i)
    for (int64_t j = 0; j < 200; ++j) direct += is_cloudy(f, i, j);
  EXPECT_EQ(static_cast<int64_t>(cells), direct);
  EXPECT_GT(static_cast<double>(cells) / static_cast<double>(clusters.size()), 10.0);  // clouds, not speckle
}

TEST(Clouds, SameSeedSameCloudsOtherSeedOtherClouds) {
  int differ = 0;
  for (int64_t i = 0; i < 100; ++i) {
    EXPECT_EQ(is_cloudy(field_with(0.4, 3), i, 2 * i), is_cloudy(field_with(0.4, 3), i, 2 * i));
    differ += is_cloudy(field_with(0.4, 3), i, 2 * i) != is_cloudy(field_with(0.4, 4), i, 2 * i);
  }
  EXPECT_GT(differ, 10);
}

class CloudsSeenFromOrbit : public ::testing::Test {
 protected:
  Scenario s;
  Instance inst = generate_instance(s, 100, 11);
};

TEST_F(CloudsSeenFromOrbit, DeltaIsZeroWithoutCloudsAndOneUnderAFullDeck) {
  for (double p : {0.0, 1.0}) {
    Scenario q = s;
    q.clouds.p_clouds = p;
    const Instance i = generate_instance(q, 20, 5);
    for (const Node& n : i.nodes) EXPECT_EQ(n.cloud_fraction, p);
  }
}

TEST_F(CloudsSeenFromOrbit, ParallaxShiftsTheLineOfSightByCloudHeightTimesTanIncidence) {
  // At the window's start the boresight is 45 deg off nadir: incidence 50.69 deg, so the line of
  // sight crosses the 10 km layer 10 * tan(50.69 deg) = 12.2 km from the target (flat estimate).
  // The target with the longest window lies under the track, where start and end look along it.
  const Target& t = *std::max_element(inst.targets.begin(), inst.targets.end(), [](const Target& a, const Target& b) {
    return a.window.duration_s() < b.window.duration_s();
  });
  const Vec3 ground = ecef_from_latlon_km(t.center, kEarthRadiusKm);
  const Vec3 sat = state_ecef(s.orbit, t.window.start_s).r_km;
  const Vec3 pierce = pierce_layer_ecef(ground, sat, kEarthRadiusKm + 10.0);
  const Vec3 above = ground.normalized() * (kEarthRadiusKm + 10.0);
  const double expected = 10.0 * std::tan(deg_to_rad(incidence_angle_deg(600.0, 45.0)));
  EXPECT_NEAR((pierce - above).norm(), expected, 0.2);
  // Start and end look through the layer ~24 km apart: well over the 5 km square and 2 km cells.
  const Vec3 pierce_end = pierce_layer_ecef(ground, state_ecef(s.orbit, t.window.end_s).r_km, kEarthRadiusKm + 10.0);
  EXPECT_GT((pierce_end - pierce).norm(), 20.0);
}

TEST_F(CloudsSeenFromOrbit, CaptureTimeChangesDeltaUnderCloudEdges) {
  int changed = 0, flips = 0;
  for (const Target& t : inst.targets) {
    const Node& first = inst.nodes[static_cast<size_t>(3 * t.id)];
    const Node& last = inst.nodes[static_cast<size_t>(3 * t.id + 2)];
    changed += std::abs(first.cloud_fraction - last.cloud_fraction) > 0.05;
    flips += (first.cloud_fraction < 0.25) != (last.cloud_fraction < 0.25);
  }
  EXPECT_GT(changed, 30);  // most windows see different clouds at their two ends
  EXPECT_GT(flips, 10);    // and for many the weather verdict itself flips
}

TEST_F(CloudsSeenFromOrbit, DeltaIsTheExactCloudyShareOfTheFootprint) {
  // Compare the clipped-polygon delta with a fine Monte Carlo over the target square.
  const Target& t = inst.targets[5];
  const double ts = inst.nodes[static_cast<size_t>(3 * t.id + 1)].t_s;
  const Vec3 sat = state_ecef(s.orbit, ts).r_km;
  const auto corners = target_corners_ecef_km(t.center, s.targets.side_km);
  const double delta = cloud_fraction_seen(inst.weather.clouds, inst.weather.frame, sat, corners);
  const int m = 200;
  int hidden = 0;
  for (int a = 0; a < m; ++a)
    for (int b = 0; b < m; ++b) {
      const double u = (a + 0.5) / m, v = (b + 0.5) / m;
      const Vec3 p = ((1 - u) * (1 - v) * corners[0] + u * (1 - v) * corners[1] + u * v * corners[2] +
                      (1 - u) * v * corners[3]).normalized() * kEarthRadiusKm;
      const CellIndex c = cloud_cell_of(inst.weather.clouds, inst.weather.frame,
                                        pierce_layer_ecef(p, sat, kEarthRadiusKm + s.clouds.altitude_km));
      hidden += is_cloudy(inst.weather.clouds, c.ix, c.iy);
    }
  EXPECT_NEAR(delta, hidden / double(m * m), 0.01);
}

}  // namespace
}  // namespace aeos
