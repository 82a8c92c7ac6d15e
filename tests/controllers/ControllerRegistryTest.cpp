// ControllerRegistry: every gain has a domain, its default lies inside it, and resolveGains()
// rejects values outside it (the loader checks the same domains at the gain's key).

#include "controllers/ControllerRegistry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace slungsim {
namespace {

TEST(ControllerRegistry, EveryDefaultAndPresetLiesInsideItsGainsDomain) {
  for (const ControllerEntry& entry : ControllerRegistry::builtIn().entries()) {
    for (const GainSpec& gain : entry.gains) {
      EXPECT_TRUE(gain.domain.accepts(gain.default_value)) << entry.name << "." << gain.name;
      EXPECT_FALSE(gain.domain.accepts(INFINITY)) << entry.name << "." << gain.name;
      EXPECT_FALSE(gain.domain.accepts(NAN)) << entry.name << "." << gain.name;
    }
    for (const auto& [preset, unused] : entry.presets) {
      EXPECT_NO_THROW((void)entry.resolveGains(preset, {})) << entry.name << " " << preset;
    }
  }
}

TEST(ControllerRegistry, ValuesOutsideTheDomainAreRejected) {
  const ControllerEntry* sm = ControllerRegistry::builtIn().find("sliding-mode");
  ASSERT_NE(sm, nullptr);
  EXPECT_EQ(sm->gain("max_tilt_rad")->domain.expectation(), "a number in (0, 1.5708)");
  try {
    (void)sm->resolveGains("", {{"max_tilt_rad", 2.0}});
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "controller 'sliding-mode' gain 'max_tilt_rad' (scenario): expected a number in (0, "
              "1.5708), got 2");
  }
  EXPECT_THROW((void)sm->resolveGains("", {{"vertical_rate_scaled_by_mass", 0.5}}),
               std::invalid_argument);
  EXPECT_NO_THROW((void)sm->resolveGains("", {{"vertical_rate_scaled_by_mass", 1.0}}));
  EXPECT_EQ(NumberRule::zeroOrOne().expectation(), "0 or 1");
}

}  // namespace
}  // namespace slungsim
