// Doubles as text for CSV files: the shortest form that reads back to the same value.
#pragma once
#include <charconv>
#include <string>

namespace aeos {

inline std::string shortest_text(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace aeos
