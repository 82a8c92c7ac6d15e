// Full simulation of the paper's abrupt stop (worlds/abrupt-stop.yaml: 0 -> 8 m/s in 5 s, then
// the velocity reference drops to 0 at t = 15 s) with the LQR baselines. The unbounded linear
// law used to command a 2 rad pitch set point from the 8 m/s velocity error, drove the collective
// into saturation (the mixer then drops roll/pitch torque) and lost the vehicle; with the
// velocity/tilt/attitude bounds and the torque headroom the run must end back at the reference.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "worlds/ScenarioLoader.hpp"
#include "worlds/ScenarioRunner.hpp"

namespace slungsim {
namespace {

class LqrAbruptStop : public ::testing::TestWithParam<std::string> {};

TEST_P(LqrAbruptStop, GivenSawtoothStopWhenRunThenVehicleRecoversAndSwingSettles) {
  // GIVEN the shipped abrupt-stop world with the LQR variant under test
  const std::string controller = GetParam();
  const Scenario sc = ScenarioLoader::loadFile(ScenarioLoader::resolve("abrupt-stop"),
                                               {"controller.name=" + controller});
  ASSERT_EQ(sc.controller.name, controller);
  // WHEN the full 30 s simulation runs
  const RunOutput out = runScenario(sc);
  // THEN it completes, ends within 1 m of the reference with the swing settled
  ASSERT_EQ(out.result.status, RunStatus::Completed) << out.result.message;
  const auto& s = out.telemetry.samples();
  ASSERT_FALSE(s.empty());
  const SimSample& last = s.back();
  EXPECT_LT(out.metrics.final_tracking_error_m, 1.0);
  EXPECT_LT((last.body.vehicles.front().p_W - last.vehicles.front().reference.p_W).norm(), 1.0);
  EXPECT_LT(std::abs(last.vehicles.front().alpha_rad), 0.1);
  double alpha_tail = 0.0, tilt_after_stop = 0.0;
  for (const SimSample& x : s) {
    if (x.t_s >= last.t_s - 2.0)
      alpha_tail = std::max(alpha_tail, std::abs(x.vehicles.front().alpha_rad));
    if (x.t_s >= 15.0)
      tilt_after_stop = std::max(tilt_after_stop, std::abs(x.vehicles.front().pitch_rad));
  }
  EXPECT_LT(alpha_tail, 0.1);
  // AND the tilt stays near the configured limit (default 0.5 rad): the vehicle never tumbles
  EXPECT_LT(tilt_after_stop, 0.6);
  // AND the swing after the stop stays off the hinge's stop: the stop acts on the hinge angle
  //     (the rod relative to the vehicle, alpha + pitch), which peaks at 0.570 rad (lqr) and
  //     0.487 rad (lqr-no-alpha) against the stop's pi/4 = 0.785 rad; required: at least 10 %
  //     clear of it. (The absolute alpha peaks higher, 1.070 and 0.989 rad, because the vehicle
  //     pitches back ~0.5 rad as it brakes.)
  ASSERT_EQ(out.metrics.stops.size(), 1u);
  const StopResponse& stop = out.metrics.stops.front();
  double hinge_peak = 0.0;
  for (const SimSample& x : s) {
    if (x.t_s >= stop.stop_time_s)
      hinge_peak = std::max(hinge_peak, std::abs(x.vehicles.front().hinge_alpha_rad));
  }
  std::printf(
      "%s: |hinge| peak %.4f rad (stop %.4f), |alpha| peak %.4f rad at %.2f s, after "
      "peak %.4f rad, settling %.2f s\n",
      controller.c_str(), hinge_peak, sc.setup.payload.alpha_limit_rad, stop.peak_alpha_rad,
      stop.peak_time_s, stop.alpha_after_peak_rad.value_or(NAN), stop.settling_time_s);
  EXPECT_NEAR(sc.setup.payload.alpha_limit_rad, M_PI / 4, 1e-15);
  EXPECT_LT(hinge_peak, 0.9 * sc.setup.payload.alpha_limit_rad);
  EXPECT_GT(hinge_peak, 0.3);  // the swing is large (the check is not vacuous)
  // ... and so the same run with a fatal stop completes too (the stop is never touched)
  const Scenario fatal =
      ScenarioLoader::loadFile(ScenarioLoader::resolve("abrupt-stop"),
                               {"controller.name=" + controller, "payload.alpha_limit.fatal=true"});
  const RunOutput fatal_out = runScenario(fatal);
  EXPECT_EQ(fatal_out.result.status, RunStatus::Completed) << fatal_out.result.message;
  EXPECT_LT(stop.alpha_after_peak_rad.value(), 0.6);
  if (controller == "lqr") {
    EXPECT_LT(stop.settling_time_s, 5.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Variants, LqrAbruptStop, ::testing::Values("lqr", "lqr-no-alpha"),
                         [](const auto& info) {
                           std::string n = info.param;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

}  // namespace
}  // namespace slungsim
