#pragma once
// How numbers look in the documents: two significant digits for errors, units for times.
#include <fmt/format.h>

#include <cmath>
#include <string>

namespace arcverify::reports {

inline std::string sci(double v) {
  return std::isfinite(v) ? fmt::format("{:.2e}", v) : "-";
}

inline std::string seconds(double v) {
  if (!std::isfinite(v)) return "-";
  if (v < 1e-3) return fmt::format("{:.1f} µs", v * 1e6);
  if (v < 1.0) return fmt::format("{:.2f} ms", v * 1e3);
  return fmt::format("{:.2f} s", v);
}

}  // namespace arcverify::reports
