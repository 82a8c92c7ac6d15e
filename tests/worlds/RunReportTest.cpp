// What a run reports beyond its numbers: values that never happened are absent (null, an empty
// cell, "n/a" / "never"), and rotors held at or banging between their bounds are warned about.
#include "worlds/RunReport.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "worlds/ScenarioLoader.hpp"
#include "worlds/ScenarioRunner.hpp"

namespace slungsim {
namespace {

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

RunOutput runWorld(const std::string& world, const std::vector<std::string>& sets,
                   Scenario* scenario = nullptr) {
  const Scenario sc = ScenarioLoader::loadFile(ScenarioLoader::resolve(world), sets);
  if (scenario) *scenario = sc;
  return runScenario(sc);
}

TEST(RunReport, AnEnvelopeTheRunEndsBeforeIsNullInTheSummaryAndNaInTheRunLine) {
  // GIVEN the abrupt stop at 15 s, whose swing peaks about 0.5 s later, cut at 16 s: the window
  // 1.0-1.5 s after the peak lies beyond the run
  Scenario sc;
  const RunOutput out = runWorld("abrupt-stop", {"duration_s=16"}, &sc);
  ASSERT_EQ(out.metrics.stops.size(), 1u);
  ASSERT_GT(out.metrics.stops[0].peak_time_s + 1.5, 16.0) << "the window must lie past the end";
  const nlohmann::json j = nlohmann::json::parse(summaryJson(sc, out));
  const nlohmann::json& m = j.at("metrics");
  // THEN every envelope after a peak is null (it was 0.0), and the run line says n/a
  for (const char* key :
       {"alpha_1s_after_peak_rad", "beta_1s_after_peak_rad", "swing_1s_after_peak_rad"}) {
    EXPECT_TRUE(m.at(key).is_null()) << key << " = " << m.at(key);
  }
  const nlohmann::json& stop = m.at("abrupt_stops").at(0);
  EXPECT_TRUE(stop.at("alpha_1s_after_peak_rad").is_null());
  EXPECT_TRUE(stop.at("swing_1s_after_peak_rad").is_null());
  // and the swing 1 s after the stop has not settled: "never", not "inf"
  EXPECT_TRUE(stop.at("settling_time_s").is_null());
  const std::string text = runReportText(sc, out);
  EXPECT_TRUE(contains(text, "1 s later n/a (the run ends first)")) << text;
  EXPECT_TRUE(contains(text, "never settles")) << text;
  EXPECT_FALSE(contains(text, "inf")) << text;
}

TEST(RunReport, TheFullAbruptStopReportsTheEnvelopeAndTheSettlingFromTheStop) {
  Scenario sc;
  const RunOutput out = runWorld("abrupt-stop", {}, &sc);
  ASSERT_EQ(out.metrics.stops.size(), 1u);
  const StopResponse& s = out.metrics.stops[0];
  ASSERT_TRUE(s.alpha_after_peak_rad.has_value());
  ASSERT_TRUE(std::isfinite(s.settling_time_s));
  const std::string text = runReportText(sc, out);
  // THEN the stop's line gives the settling time from the stop, as summary.json does
  std::ostringstream expected;
  expected << "settles " << s.settling_time_s << " s after the stop";
  EXPECT_TRUE(contains(text, expected.str())) << text;
  EXPECT_FALSE(contains(text, "warning:")) << text;
}

TEST(RunReport, A3DRunShowsTheLateralSwing) {
  Scenario sc;
  const RunOutput out = runWorld("crosswind-hover", {}, &sc);
  const std::string text = runReportText(sc, out);
  std::ostringstream expected;
  expected << "beta peak " << out.metrics.beta_peak_rad << " rad";
  EXPECT_TRUE(contains(text, expected.str())) << text;
  // a planar run does not
  Scenario planar;
  const RunOutput flat = runWorld("hover", {}, &planar);
  EXPECT_FALSE(contains(runReportText(planar, flat), "beta peak"));
}

TEST(RunReport, ADragLimitCycleWarnsOfSaturationAndChatter) {
  // GIVEN strong vehicle and rotor drag and twice the paper's swing gain, which drive the
  // sliding-mode law into a limit cycle where two rotors bang between 0 and f_max. (Drag alone
  // did so while the rod's stop rebounded, Bullet's joint limit returning up to 0.2 of each
  // impact; with the inelastic stop it saturates 2 % of the time and does not chatter.)
  Scenario sc;
  const RunOutput out =
      runWorld("abrupt-stop",
               {"drag.vehicle_cd_area_m2=[0.015,0.015,0.04]", "drag.rotor_drag_N_s_m=[0.25,0.25,0]",
                "controller.gains.k_alpha_m_s_rad=2"},
               &sc);
  ASSERT_EQ(out.result.status, RunStatus::Completed);
  // THEN the saturated time, counted here from the logged rotor forces, is what is warned about
  const auto& samples = out.telemetry.samples();
  const double f_max = sc.setup.vehicles[0].params.rotors.max_thrust_N;
  double saturated_s = 0.0;
  std::vector<int> rehits(4, 0);
  std::vector<bool> at(4, false), left(4, false);
  std::vector<double> left_t(4, 0.0);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    bool any = false;
    for (int i = 0; i < 4; ++i) {
      const double f = samples[k].vehicles.front().rotor_command_N[i];
      const bool bound = f <= 1e-9 || f >= f_max * (1 - 1e-9);
      const double t = samples[k].t_s;
      if (bound && !at[i] && left[i] && t - left_t[i] <= 0.5) ++rehits[i];
      if (!bound && at[i]) {
        left[i] = true;
        left_t[i] = t;
      }
      at[i] = bound;
      any = any || bound;
    }
    if (any && k + 1 < samples.size()) saturated_s += samples[k + 1].t_s - samples[k].t_s;
  }
  const Metrics& m = out.metrics;
  EXPECT_NEAR(m.command_saturation_time_s, saturated_s, 1e-9);
  EXPECT_GT(saturated_s, 0.05 * m.duration_s);
  EXPECT_TRUE(m.saturation_warning);
  EXPECT_EQ(m.rotor_bound_rehits, rehits);
  ASSERT_FALSE(m.chattering_rotors.empty());
  for (int rotor : m.chattering_rotors) EXPECT_GE(rehits[rotor - 1], 10) << rotor;
  const std::string text = runReportText(sc, out);
  EXPECT_TRUE(contains(text, "warning: a rotor was commanded to its thrust bound")) << text;
  EXPECT_TRUE(contains(text, "chatter")) << text;
  const nlohmann::json w = nlohmann::json::parse(summaryJson(sc, out)).at("warnings");
  EXPECT_TRUE(w.at("rotor_saturation").get<bool>());
  EXPECT_TRUE(w.at("rotor_chatter").get<bool>());
  EXPECT_EQ(w.at("rotors").at("chattering").get<std::vector<int>>(), m.chattering_rotors);
  EXPECT_EQ(w.at("rotors").at("bound_rehits").get<std::vector<int>>(), rehits);
}

}  // namespace
}  // namespace slungsim
