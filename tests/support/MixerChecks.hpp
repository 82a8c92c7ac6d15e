#pragma once
// The mixer's saturation strategy, checked the same way for every rotor layout: a yaw request
// that cannot be met with 8 N of thrust and 0.3 N m of pitch keeps the thrust and the pitch,
// keeps every rotor in [0, 4] N, and gives up yaw. Returns the wrench the rotors produce.
#include <gtest/gtest.h>

#include "engine/Mixer.hpp"

namespace slungsim::testing {

inline Command expectSaturationKeepsThrustAndPitchDropsYaw(const Mixer& mixer) {
  Command c;
  c.thrust_N = 8.0;
  c.torque_B_Nm = {0.0, 0.3, 0.2};
  const auto f = mixer.rotorForces_N(c);
  for (double v : f) {
    EXPECT_GE(v, 0.0);
    EXPECT_LE(v, 4.0);
  }
  const Command back = mixer.wrench(f);
  EXPECT_NEAR(back.thrust_N, 8.0, 1e-9);
  EXPECT_NEAR(back.torque_B_Nm.y(), 0.3, 1e-9);
  EXPECT_LT(back.torque_B_Nm.z(), 0.2);
  return back;
}

}  // namespace slungsim::testing
