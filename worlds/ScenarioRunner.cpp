#include "worlds/ScenarioRunner.hpp"

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "engine/AeroFields.hpp"
#include "engine/RandomStreams.hpp"

namespace slungsim {
namespace {

nlohmann::json number(double v) {
  if (std::isfinite(v)) return v;
  return nullptr;  // JSON has no Inf/NaN: "never" and "undefined" become null
}

nlohmann::json vec(const Eigen::Vector3d& v) {
  return {number(v.x()), number(v.y()), number(v.z())};
}

}  // namespace

std::unique_ptr<Simulation> buildSimulation(const Scenario& scenario) {
  const PlantModel plant = plantModelFor(scenario.setup);
  auto controller = ControllerRegistry::builtIn().make(
      scenario.controller.name, scenario.controller.preset, scenario.controller.gains, plant);
  auto sim = std::make_unique<Simulation>(scenario.setup, std::move(controller),
                                          makeReference(scenario.reference));
  if (scenario.aero.enabled()) {
    AeroFields aero = makeAeroFields(scenario.aero, RandomStreams(scenario.setup.sim.seed));
    if (aero.wind) {
      sim->addTickHook([wind = aero.wind](double t_s) { wind->advanceTo(t_s); });
    }
    for (auto& field : aero.fields) sim->addForceField(std::move(field));
  }
  return sim;
}

RunOutput runScenario(const Scenario& scenario, const RunOptions& options) {
  std::unique_ptr<Simulation> sim = buildSimulation(scenario);
  RunOutput out;
  out.controller_name = std::string(sim->controller().name());
  const auto& rates = scenario.setup.sim.rates;
  out.telemetry.reserve(static_cast<std::size_t>(sim->totalTicks() / rates.log_period_ticks + 2));
  sim->addObserver(rates.log_period_ticks, [&out](const SimSample& s) { out.telemetry.record(s); });
  for (const auto& [period, observer] : options.observers) sim->addObserver(period, observer);
  try {
    out.result = sim->run(options.stop_requested);
  } catch (...) {
    // An observer (e.g. the video recorder) failed mid-run: keep the telemetry up to that point
    // (complete rows, atomically written), then report the error.
    if (!options.out_dir.empty() && !out.telemetry.samples().empty()) {
      std::filesystem::create_directories(options.out_dir);
      out.telemetry.writeCsv(options.out_dir + "/telemetry.csv");
    }
    throw;
  }
  const auto stops =
      sim->reference().abruptChangeTimes_s(scenario.setup.sim.duration_s, 1.0 / rates.logRate_hz());
  out.metrics = computeMetrics(out.telemetry.samples(), stops,
                               scenario.setup.vehicle.rotors.max_thrust_N, options.metrics);
  if (!options.out_dir.empty()) {
    std::filesystem::create_directories(options.out_dir);
    out.telemetry.writeCsv(options.out_dir + "/telemetry.csv");
    writeFileAtomically(options.out_dir + "/summary.json", summaryJson(scenario, out));
  }
  return out;
}

std::string summaryJson(const Scenario& sc, const RunOutput& out) {
  const auto& rates = sc.setup.sim.rates;
  const Metrics& m = out.metrics;
  nlohmann::ordered_json j;
  j["scenario"] = sc.name;
  j["source"] = sc.source_path;
  j["controller"] = out.controller_name;
  j["controller_preset"] = sc.controller.preset;
  j["reference"] = std::string(toString(sc.reference.kind));
  j["seed"] = sc.setup.sim.seed;
  j["rates"] = {{"physics_hz", rates.physics_rate_hz},
                {"control_hz", rates.controlRate_hz()},
                {"log_hz", rates.logRate_hz()},
                {"control_period_ticks", rates.control_period_ticks},
                {"log_period_ticks", rates.log_period_ticks}};
  j["status"] = std::string(toString(out.result.status));
  j["message"] = out.result.message;
  j["simulated_time_s"] = out.result.t_end_s;
  j["duration_requested_s"] = sc.setup.sim.duration_s;
  j["ticks"] = out.result.ticks;
  j["wall_time_s"] = out.result.wall_time_s;
  j["real_time_factor"] = out.result.realTimeFactor();
  nlohmann::ordered_json metrics;
  metrics["final_position_m"] = vec(m.final_position_W_m);
  metrics["alpha_peak_rad"] = number(m.alpha_peak_rad);
  metrics["alpha_peak_time_s"] = number(m.alpha_peak_time_s);
  metrics["alpha_rms_rad"] = number(m.alpha_rms_rad);
  metrics["alpha_settling_time_s"] = number(m.alpha_settling_time_s);
  metrics["alpha_settle_threshold_rad"] = 0.05;
  metrics["alpha_1s_after_peak_rad"] = number(m.alpha_after_peak_rad);
  metrics["tracking_error_rms_m"] = number(m.tracking_error_rms_m);
  metrics["tracking_error_max_m"] = number(m.tracking_error_max_m);
  metrics["final_tracking_error_m"] = number(m.final_tracking_error_m);
  metrics["thrust_effort_N2s"] = number(m.thrust_effort_N2s);
  metrics["torque_effort_N2m2s"] = number(m.torque_effort_N2m2s);
  metrics["thrust_saturation_time_s"] = number(m.thrust_saturation_time_s);
  metrics["max_tilt_rad"] = number(m.max_tilt_rad);
  metrics["wind_mean_m_s"] = number(m.wind_mean_m_s);
  metrics["wind_peak_m_s"] = number(m.wind_peak_m_s);
  nlohmann::ordered_json stops = nlohmann::ordered_json::array();
  for (const StopResponse& s : m.stops) {
    stops.push_back({{"stop_time_s", number(s.stop_time_s)},
                     {"peak_alpha_rad", number(s.peak_alpha_rad)},
                     {"peak_time_s", number(s.peak_time_s)},
                     {"alpha_1s_after_peak_rad", number(s.alpha_after_peak_rad)},
                     {"settling_time_s", number(s.settling_time_s)}});
  }
  metrics["abrupt_stops"] = stops;
  j["metrics"] = metrics;
  j["warnings"] = {{"controller_failsafe", out.result.controller_failsafe_count},
                   {"first_failsafe_time_s", number(out.result.first_failsafe_time_s)}};
  return j.dump(2) + "\n";
}

}  // namespace slungsim
