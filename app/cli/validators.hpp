// CLI11 validators the subcommands share, for what CLI11's own checks let through: a "-1" or
// "18446744073709551616" seed (strtoull wraps or saturates it silently), and NaN, which passes
// CLI::PositiveNumber because every comparison with NaN is false.
#pragma once
#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>

namespace aeos::cli {

/// A seed: decimal digits only, at most 2^64 - 1.
inline CLI::Validator seed_validator() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        uint64_t v = 0;
        const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
        if (s.empty() || s[0] == '-' || s[0] == '+' || r.ec != std::errc() || r.ptr != s.data() + s.size())
          return "Value " + s + " is not a seed (an integer in [0, 18446744073709551615])";
        return {};
      },
      "UINT64", "seed");
}

/// A positive, finite number.
inline CLI::Validator finite_positive() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        double v = 0.0;
        const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
        if (r.ec != std::errc() || r.ptr != s.data() + s.size() || !std::isfinite(v) || !(v > 0.0))
          return "Value " + s + " is not a positive finite number";
        return {};
      },
      "POSITIVE", "finite positive");
}

/// A finite number (a time in seconds: NaN or inf would otherwise reach the renderer's range check
/// as a confusing "need from <= to (got nan ...)").
inline CLI::Validator finite_number() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        double v = 0.0;
        const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
        if (r.ec != std::errc() || r.ptr != s.data() + s.size() || !std::isfinite(v))
          return "Value " + s + " is not a finite number";
        return {};
      },
      "FINITE", "finite");
}

}  // namespace aeos::cli
