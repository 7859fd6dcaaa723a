#include <gtest/gtest.h>

#include "core/geometry/transition.hpp"

namespace aeos {
namespace {

constexpr double kEps = 1e-9;

TEST(Transition, Eq1AtEveryBoundaryAndInside) {
  EXPECT_DOUBLE_EQ(transition_time_s(0.0), 11.66);
  EXPECT_DOUBLE_EQ(transition_time_s(10.0), 11.66);               // <= 10 deg: constant
  EXPECT_NEAR(transition_time_s(10.0 + kEps), 5.0 + 10.0 / 1.5, 1e-8);  // 11.667
  EXPECT_NEAR(transition_time_s(20.0), 5.0 + 20.0 / 1.5, 1e-12);
  EXPECT_DOUBLE_EQ(transition_time_s(30.0), 25.0);                // 5 + 30/1.5
  EXPECT_NEAR(transition_time_s(30.0 + kEps), 25.0, 1e-8);        // 10 + 30/2
  EXPECT_DOUBLE_EQ(transition_time_s(45.0), 32.5);
  EXPECT_DOUBLE_EQ(transition_time_s(60.0), 40.0);                // 10 + 60/2
  EXPECT_NEAR(transition_time_s(60.0 + kEps), 40.0, 1e-8);        // 16 + 60/2.5
  EXPECT_DOUBLE_EQ(transition_time_s(75.0), 46.0);
  EXPECT_DOUBLE_EQ(transition_time_s(90.0), 52.0);                // 16 + 90/2.5
  EXPECT_NEAR(transition_time_s(90.0 + kEps), 52.0, 1e-8);        // 22 + 90/3
  EXPECT_DOUBLE_EQ(transition_time_s(120.0), 62.0);
}

TEST(Transition, Eq1IsNonDecreasing) {
  double prev = transition_time_s(0.0);
  for (double a = 0.0; a <= 200.0; a += 0.01) {
    const double t = transition_time_s(a);
    EXPECT_GE(t, prev - 1e-12) << a;
    prev = t;
  }
}

TEST(Transition, Eq2SumsAbsoluteDifferences) {
  const Attitude a{10.0, -5.0, 3.0}, b{-20.0, 15.0, -2.0};
  EXPECT_DOUBLE_EQ(transition_angle_deg(a, b), 30.0 + 20.0 + 5.0);
  EXPECT_DOUBLE_EQ(transition_angle_deg(b, a), 55.0);
  EXPECT_DOUBLE_EQ(transition_angle_deg(a, a), 0.0);
  EXPECT_DOUBLE_EQ(transition_time_s(a, b), 10.0 + 55.0 / 2.0);
}

}  // namespace
}  // namespace aeos

namespace aeos {
namespace {

// The scheduling layer relies on this (docs/model.md, section 13): with eq. (2) a metric, a
// subadditive eq. (1) makes the graph's edges transitive.
TEST(Transition, Eq1IsSubadditive) {
  for (double a = 0.0; a <= 200.0; a += 0.25)
    for (double b = a; b <= 200.0; b += 0.25)
      ASSERT_LE(transition_time_s(a + b), transition_time_s(a) + transition_time_s(b)) << a << " " << b;
}

}  // namespace
}  // namespace aeos
