// format_mm.h — lengths for messages: "0.2", "26.106", "170", not std::to_string's
// "0.200000" and "170.000000".
#pragma once

#include <array>
#include <cmath>
#include <cstdio>
#include <string>

#include "interlock/vec3.h"

namespace interlock {

/// Millimetres to three decimals, trailing zeros dropped ("26.106", "0.2", "170"); below a
/// thousandth three significant digits ("0.000125"); non-finite values as "inf" / "nan".
inline std::string format_mm(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  if (v != 0 && std::abs(v) < 1e-3) {
    std::snprintf(buf, sizeof buf, "%.3g", v);
    return buf;
  }
  std::snprintf(buf, sizeof buf, "%.3f", v);
  std::string s = buf;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  if (s == "-0") s = "0";
  return s;
}

/// A box's size, "120.5 x 80 x 60" (mm, without the unit).
inline std::string format_size(const Vec3& e) { return format_mm(e.x) + " x " + format_mm(e.y) + " x " + format_mm(e.z); }
inline std::string format_size(const std::array<double, 3>& e) {
  return format_mm(e[0]) + " x " + format_mm(e[1]) + " x " + format_mm(e[2]);
}

}  // namespace interlock
