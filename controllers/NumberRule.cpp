#include "controllers/NumberRule.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace slungsim {

bool NumberRule::accepts(double v) const {
  if (std::isnan(v)) return false;
  if (std::isinf(v)) return allow_infinity && v > 0;
  if (flag) return v == 0.0 || v == 1.0;
  return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
}

std::string NumberRule::expectation() const {
  if (flag) return "0 or 1";
  std::string words = "a number in " + std::string(lo_open ? "(" : "[") + numberText(lo) + ", " +
                      numberText(hi) + (hi_open ? ")" : "]");
  return allow_infinity ? words + " or .inf" : words;
}

std::string numberText(double v) {
  return numberText(v, 6);
}

std::string numberText(double v, int significant_digits) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.*g", significant_digits, v);
  return buffer;
}

std::string roundTripText(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  char buffer[40];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);  // shortest round trip
  return std::string(buffer, result.ptr);
}

}  // namespace slungsim
