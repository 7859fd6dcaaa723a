#include <gtest/gtest.h>

#include <cmath>

#include "core/weather/turbulence.hpp"

namespace aeos {
namespace {

TurbulenceField field_with(double p) {
  TurbulenceParams t;
  t.p_cn2 = p;
  return {t, 99};
}

TEST(Turbulence, FractionAboveTheThresholdMeetsPCn2) {
  for (double p : {0.0, 0.2, 0.4, 1.0}) {
    const TurbulenceField f = field_with(p);
    int above = 0, n = 0;
    for (int64_t i = 0; i < 300; ++i)
      for (int64_t j = 0; j < 300; ++j, ++n) above += cn2_of_cell(f, i, j) > f.params.cn2_max;
    EXPECT_NEAR(above / double(n), p, 0.01) << p;
  }
}

TEST(Turbulence, ValuesStayWithinTheDocumentedDecades) {
  const TurbulenceField f = field_with(0.3);
  for (int64_t i = 0; i < 1000; ++i) {
    const double v = cn2_of_cell(f, i, -i);
    EXPECT_GT(v, 1e-2 * f.params.cn2_max);
    EXPECT_LT(v, 10.0 * f.params.cn2_max);
  }
}

TEST(Turbulence, NeighbouringCellsAreIndependent) {
  const TurbulenceField f = field_with(0.3);
  // Correlation of the "above" indicator between horizontal neighbours.
  double sx = 0, sy = 0, sxy = 0, sxx = 0;
  int n = 0;
  for (int64_t i = 0; i < 300; ++i)
    for (int64_t j = 0; j < 300; ++j, ++n) {
      const double a = cn2_of_cell(f, i, j) > f.params.cn2_max, b = cn2_of_cell(f, i + 1, j) > f.params.cn2_max;
      sx += a, sy += b, sxy += a * b, sxx += a * a;
    }
  const double mx = sx / n, my = sy / n;
  const double cov = sxy / n - mx * my, var = sxx / n - mx * mx;
  EXPECT_LT(std::abs(cov / var), 0.02);
}

}  // namespace
}  // namespace aeos
