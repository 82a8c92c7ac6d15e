// Full simulation of the paper's abrupt stop (worlds/abrupt-stop.yaml: 0 -> 8 m/s in 5 s, then
// the velocity reference drops to 0 at t = 15 s) with the LQR baselines. The unbounded linear
// law used to command a 2 rad pitch set point from the 8 m/s velocity error, drove the collective
// into saturation (the mixer then drops roll/pitch torque) and lost the vehicle; with the
// velocity/tilt/attitude bounds and the torque headroom the run must end back at the reference.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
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
  EXPECT_LT((last.body.p_vehicle_W - last.reference.p_W).norm(), 1.0);
  EXPECT_LT(std::abs(last.alpha_rad), 0.1);
  double alpha_tail = 0.0, tilt_after_stop = 0.0;
  for (const SimSample& x : s) {
    if (x.t_s >= last.t_s - 2.0) alpha_tail = std::max(alpha_tail, std::abs(x.alpha_rad));
    if (x.t_s >= 15.0) tilt_after_stop = std::max(tilt_after_stop, std::abs(x.pitch_rad));
  }
  EXPECT_LT(alpha_tail, 0.1);
  // AND the tilt stays near the configured limit (default 0.5 rad): the vehicle never tumbles
  EXPECT_LT(tilt_after_stop, 0.6);
  // AND the swing after the stop stays off the hinge's pi/4 stop range and settles (for lqr,
  //     whose alpha feedback damps it, within 5 s of the stop)
  ASSERT_EQ(out.metrics.stops.size(), 1u);
  const StopResponse& stop = out.metrics.stops.front();
  EXPECT_LT(stop.peak_alpha_rad, 1.3);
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
