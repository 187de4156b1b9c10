// Numbers in the planner's status reasons and error messages (private to the core library).
#pragma once

#include <cstdio>
#include <string>

namespace asu::planner {

// Fixed-point with the given decimals: "120", "2.3".
inline std::string FixedText(double v, int decimals = 0) {
  char buf[48];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
  return buf;
}

// Four significant digits, for values of any scale (configuration): "0.01", "100", "1.5e+06".
inline std::string ShortText(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.4g", v);
  return buf;
}

}  // namespace asu::planner
