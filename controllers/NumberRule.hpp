#pragma once
// The domain of a number, as every layer states it: a scenario key (worlds/ScenarioKeys.hpp), a
// controller gain (controllers/ControllerRegistry.hpp). One type, so a gain and a key are checked
// and described alike ("expected a number in (0, 1e+06], got ...").

#include <string>

namespace slungsim {

/// A closed or open interval, finite unless allow_infinity, or a 0/1 flag. With no explicit
/// bound a number must lie within +-kMaxMagnitude (SI units), so that no input can ask for
/// absurd work or overflow the physics.
struct NumberRule {
  static constexpr double kMaxMagnitude = 1e6;
  double lo = -kMaxMagnitude;
  double hi = kMaxMagnitude;
  bool lo_open = false;
  bool hi_open = false;
  bool allow_infinity = false;  ///< +inf accepted (written .inf), e.g. "no end"
  bool flag = false;            ///< exactly 0 or 1 (a gain that switches a term on)

  bool accepts(double v) const;
  /// "a number in (0, 1e+06]", "a number in [0, 1e+06] or .inf", "0 or 1".
  std::string expectation() const;

  static NumberRule any(double max_abs = kMaxMagnitude) { return {-max_abs, max_abs}; }
  static NumberRule positive(double hi = kMaxMagnitude) { return {0.0, hi, true, false}; }
  static NumberRule nonNegative(double hi = kMaxMagnitude) { return {0.0, hi}; }
  static NumberRule between(double lo, double hi) { return {lo, hi}; }
  static NumberRule open(double lo, double hi) { return {lo, hi, true, true}; }
  static NumberRule zeroOrOne() { return {0.0, 1.0, false, false, false, true}; }
  /// The same interval with +inf (written .inf) also accepted.
  NumberRule orInfinity() const {
    NumberRule r = *this;
    r.allow_infinity = true;
    return r;
  }
};

/// A number for messages: "0.2", "1e+06", "3.14159" (six significant digits).
std::string numberText(double v);
std::string numberText(double v, int significant_digits);
/// The shortest text that reads back as exactly `v` ("0.1", "1e+06", ".inf" for +inf, "-.inf",
/// ".nan"), for files that must round-trip (scenario.yaml).
std::string roundTripText(double v);

}  // namespace slungsim
