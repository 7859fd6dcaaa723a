#include <gtest/gtest.h>

#include <cmath>

#include "core/geometry/visibility.hpp"
#include "core/scenario/placement.hpp"
#include "core/scenario/scenario.hpp"

namespace aeos {
namespace {

const Scenario kScenario;  // Table I, case 1
constexpr double kMid = 800.0;

Window window_at_offset(double cross_km, const AttitudeLimits& limits = kScenario.agility) {
  const LatLon p = offset_from_track(kScenario.orbit, kMid, cross_km);
  const auto w = pass_window(kScenario.orbit, p, limits, kMid);
  return w.value_or(Window{0, 0});
}

TEST(Visibility, TargetUnderTheTrackHasZeroRollAtTheMiddleOfItsWindow) {
  const LatLon p = offset_from_track(kScenario.orbit, kMid, 0.0);
  const auto w = pass_window(kScenario.orbit, p, kScenario.agility, kMid);
  ASSERT_TRUE(w);
  // Under the 45 deg cone a pass over the target lasts ~181 s (Table I's upper bound: 185 s).
  EXPECT_NEAR(w->duration_s(), 181.0, 2.0);
  const double middle = 0.5 * (w->start_s + w->end_s);
  EXPECT_NEAR(middle, kMid, 0.05);
  const LookGeometry g = look_geometry(kScenario.orbit, p, middle);
  EXPECT_NEAR(g.attitude.roll_deg, 0.0, 0.05);
  EXPECT_NEAR(g.attitude.pitch_deg, 0.0, 0.05);
  EXPECT_LT(g.off_nadir_deg, 0.05);
  // At both edges the boresight sits on the cone.
  EXPECT_NEAR(look_geometry(kScenario.orbit, p, w->start_s).off_nadir_deg, 45.0, 1e-5);
  EXPECT_NEAR(look_geometry(kScenario.orbit, p, w->end_s).off_nadir_deg, 45.0, 1e-5);
}

TEST(Visibility, EdgesAreFoundToBetterThanAMillisecond) {
  const LatLon p = offset_from_track(kScenario.orbit, kMid, 350.0);
  const auto w = pass_window(kScenario.orbit, p, kScenario.agility, kMid);
  ASSERT_TRUE(w);
  auto margin = [&](double t) { return visibility_margin_deg(look_geometry(kScenario.orbit, p, t), kScenario.agility); };
  EXPECT_LT(margin(w->start_s - 1e-3), 0.0);
  EXPECT_GT(margin(w->start_s + 1e-3), 0.0);
  EXPECT_GT(margin(w->end_s - 1e-3), 0.0);
  EXPECT_LT(margin(w->end_s + 1e-3), 0.0);
}

TEST(Visibility, TargetBeyondTheRollLimitHasNoWindow) {
  // The 45 deg cone reaches 5.69 deg of Earth-central angle = 633 km from the track.
  EXPECT_GT(window_at_offset(600.0).duration_s(), 0.0);
  EXPECT_FALSE(pass_window(kScenario.orbit, offset_from_track(kScenario.orbit, kMid, 700.0), kScenario.agility, kMid));
  EXPECT_FALSE(pass_window(kScenario.orbit, offset_from_track(kScenario.orbit, kMid, -700.0), kScenario.agility, kMid));
}

TEST(Visibility, ConeWindowsShrinkWithCrossTrackOffsetAsTableIImplies) {
  // Outside estimates for a non-rotating Earth: 174 s at 200 km, 142 s at 400 km, 58 s at 600 km.
  EXPECT_NEAR(window_at_offset(200.0).duration_s(), 174.0, 4.0);
  EXPECT_NEAR(window_at_offset(400.0).duration_s(), 142.0, 4.0);
  EXPECT_NEAR(window_at_offset(600.0).duration_s(), 58.0, 5.0);
  double prev = 1e9;
  for (double d = 0.0; d < 630.0; d += 30.0) {
    const double w = window_at_offset(d).duration_s();
    EXPECT_LT(w, prev) << d;
    prev = w;
  }
}

TEST(Visibility, SeparateRollAndPitchLimitsGiveWindowsThatGrowWithOffset) {
  AttitudeLimits box = kScenario.agility;
  box.off_nadir_max_deg = 90.0;
  EXPECT_GT(window_at_offset(600.0, box).duration_s(), window_at_offset(0.0, box).duration_s());
  EXPECT_NEAR(window_at_offset(600.0, box).duration_s(), 268.0, 8.0);
}

TEST(Visibility, CandidateTimesSpreadEvenlyOverTheWindow) {
  const Window w{100.0, 160.15};
  const auto k3 = candidate_times_s(w, 0.15, 3);
  ASSERT_EQ(k3.size(), 3u);
  EXPECT_DOUBLE_EQ(k3[0], 100.0);
  EXPECT_DOUBLE_EQ(k3[1], 130.0);
  EXPECT_DOUBLE_EQ(k3[2], 160.0);  // the last capture ends at ew (eq. 4b)
  const auto k1 = candidate_times_s(w, 0.15, 1);
  ASSERT_EQ(k1.size(), 1u);
  EXPECT_DOUBLE_EQ(k1[0], 130.0);
  const auto k5 = candidate_times_s(w, 0.15, 5);
  ASSERT_EQ(k5.size(), 5u);
  EXPECT_DOUBLE_EQ(k5[1] - k5[0], 15.0);
  EXPECT_TRUE(candidate_times_s(Window{0.0, 0.1}, 0.15, 3).empty());
}

}  // namespace
}  // namespace aeos
