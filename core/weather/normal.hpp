// Standard normal distribution helpers.
#pragma once

namespace aeos {

/// Phi(x), the standard normal CDF.
double normal_cdf(double x);
/// Phi^-1(p) for p in (0, 1), by bisection on Phi to 1e-12 (called once per instance, not hot).
double normal_quantile(double p);

}  // namespace aeos
