#include "worlds/ScenarioRunner.hpp"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "controllers/ControllerRegistry.hpp"
#include "engine/BuildInfo.hpp"
#include "engine/MetricsAccumulator.hpp"
#include "engine/OutputFiles.hpp"
#include "engine/TelemetryCsvWriter.hpp"
#include "worlds/ScenarioSchema.hpp"
#include "worlds/SceneSummary.hpp"
#include "worlds/Sha256.hpp"

namespace slungsim {
namespace {

nlohmann::json number(double v) {
  if (std::isfinite(v)) return v;
  return nullptr;  // JSON has no Inf/NaN: "never" and "undefined" become null
}

/// A value that may not have happened (Metrics.hpp): null when absent.
nlohmann::json number(const std::optional<double>& v) {
  return v ? number(*v) : nlohmann::json(nullptr);
}

nlohmann::json vec(const Eigen::Vector3d& v) {
  return {number(v.x()), number(v.y()), number(v.z())};
}

}  // namespace

std::unique_ptr<Simulation> buildSimulation(const Scenario& scenario) {
  const PlantModel plant = plantModelFor(scenario.setup);
  auto controller = ControllerRegistry::builtIn().make(
      scenario.controller.name, scenario.controller.preset, scenario.controller.gains, plant);
  return makeSimulation(scenario.setup, std::move(controller), makeReference(scenario.reference));
}

MetricsAccumulator metricsAccumulatorFor(const Scenario& scenario,
                                         const ReferenceTrajectory& reference,
                                         const MetricsOptions& options) {
  // Stops within the run only, no closer than one log period (what the metrics can resolve).
  const double log_period_s = 1.0 / scenario.setup.sim.rates.logRate_hz();
  return MetricsAccumulator(
      reference.abruptChangeTimes_s(scenario.setup.sim.duration_s, log_period_s),
      scenario.setup.vehicles[0].params.rotors.max_thrust_N, options);
}

namespace {

/// The run's output files: telemetry streamed to a temporary while the run goes, the summary
/// written at the end, both renamed into the folder together (OutputFiles.hpp).
class RunOutputFiles {
 public:
  RunOutputFiles(const std::string& dir, bool with_telemetry, const PayloadParams& payload)
      : dir_(dir) {
    std::filesystem::create_directories(dir_);
    removeStaleTemporaries(dir_);
    if (with_telemetry) {
      telemetry_ =
          std::make_unique<TelemetryCsvWriter>(dir_ + "/telemetry.csv", telemetryColumns(payload));
    }
  }
  /// Null when the run keeps no telemetry file.
  TelemetryCsvWriter* telemetry() { return telemetry_.get(); }

  /// Telemetry, the resolved scenario and the summary as one set.
  void commit(const std::string& scenario_yaml, const std::string& summary_json) {
    if (telemetry_) telemetry_->finish();  // on failure its writer removes its temporary
    std::vector<std::pair<std::string, std::string>> files;  // (temporary, final)
    try {
      for (const auto& [name, contents] :
           {std::pair{kScenarioFile, &scenario_yaml}, std::pair{"summary.json", &summary_json}}) {
        const std::string path = dir_ + "/" + name;
        files.emplace_back(temporaryPathFor(path), path);
        writeTemporaryFile(files.back().first, *contents);
      }
    } catch (...) {
      for (const auto& [temporary, unused] : files) ::unlink(temporary.c_str());
      throw;  // the telemetry temporary is removed by its writer
    }
    if (telemetry_) {
      files.insert(files.begin(), {telemetry_->temporaryPath(), telemetry_->path()});
      telemetry_->releaseTemporary();  // commitTogether renames it, or removes it on failure
    }
    commitTogether(dir_, files);
  }

  /// After a failure mid-run: the complete rows so far, without a summary. Never throws.
  void commitTelemetryOnly() noexcept {
    try {
      if (telemetry_ && !telemetry_->failed() && telemetry_->rows() > 0) telemetry_->commit();
    } catch (...) {
      // the original error is the one to report
    }
  }

 private:
  std::string dir_;
  std::unique_ptr<TelemetryCsvWriter> telemetry_;
};

}  // namespace

RunOutput runScenario(const Scenario& scenario, const RunOptions& options) {
  std::unique_ptr<Simulation> sim = buildSimulation(scenario);
  RunOutput out;
  out.controller_name = std::string(sim->controller().name());
  if (scenario.setup.payload.kind != PayloadKind::Rod) {
    if (const ControllerEntry* e = ControllerRegistry::builtIn().find(scenario.controller.name)) {
      out.controller_note = e->payload_model_note;
    }
  }
  std::unique_ptr<RunOutputFiles> files;
  if (!options.out_dir.empty()) {
    files = std::make_unique<RunOutputFiles>(options.out_dir, options.write_telemetry,
                                             scenario.setup.payload);
  }
  MetricsAccumulator metrics = metricsAccumulatorFor(scenario, sim->reference(), options.metrics);
  const bool keep = options.keep_samples;
  TelemetryCsvWriter* csv = files ? files->telemetry() : nullptr;
  sim->addObserver(scenario.setup.sim.rates.log_period_ticks,
                   [&out, &metrics, csv, keep](const SimSample& s) {
                     metrics.add(s);
                     if (keep) out.telemetry.record(s);
                     if (csv) csv->write(s);
                   });
  for (const auto& [period, observer] : options.observers) sim->addObserver(period, observer);
  try {
    out.result = sim->run(options.stop_requested);
  } catch (...) {
    // An observer (e.g. the video recorder, or the telemetry file on a full disk) failed mid-run:
    // keep the telemetry up to that point (complete rows) if it can be kept, then report.
    if (files) files->commitTelemetryOnly();
    throw;
  }
  out.metrics = metrics.result();
  if (files) {
    const std::string scenario_yaml = resolvedScenarioYaml(scenario);
    out.scenario_sha256 = sha256Hex(scenario_yaml);
    files->commit(scenario_yaml, summaryJson(scenario, out, options.labels));
  }
  return out;
}

namespace {

/// The lateral swing beta, the swing magnitude sqrt(alpha^2 + beta^2) and the lateral tracking
/// error (keys added after the planar ones, so those keep their place and values).
void addSwingMetrics(nlohmann::ordered_json& metrics, const Metrics& m) {
  metrics["beta_peak_rad"] = number(m.beta_peak_rad);
  metrics["beta_peak_time_s"] = number(m.beta_peak_time_s);
  metrics["beta_rms_rad"] = number(m.beta_rms_rad);
  metrics["beta_settling_time_s"] = number(m.beta_settling_time_s);
  metrics["beta_1s_after_peak_rad"] = number(m.beta_after_peak_rad);
  metrics["swing_peak_rad"] = number(m.swing_peak_rad);
  metrics["swing_peak_time_s"] = number(m.swing_peak_time_s);
  metrics["swing_rms_rad"] = number(m.swing_rms_rad);
  metrics["swing_settling_time_s"] = number(m.swing_settling_time_s);
  metrics["swing_1s_after_peak_rad"] = number(m.swing_after_peak_rad);
  metrics["lateral_error_rms_m"] = number(m.lateral_error_rms_m);
  metrics["lateral_error_max_m"] = number(m.lateral_error_max_m);
  metrics["final_lateral_error_m"] = number(m.final_lateral_error_m);
}

/// What a study must not read as physics: the controller's fail-safe, rotors held at a bound for
/// a share of the run, rotors going back to a bound again and again (a limit cycle of the
/// actuators).
nlohmann::ordered_json warningsJson(const RunOutput& out) {
  const Metrics& m = out.metrics;
  // Scalars first (a sweep's results.csv has a column for each, true/false as 1/0), the
  // per-rotor lists in "rotors" (not in the table).
  return {{"controller_failsafe", out.result.controller_failsafe_count},
          {"first_failsafe_time_s", number(out.result.first_failsafe_time_s)},
          {"rotor_saturation", m.saturation_warning},
          {"rotor_saturated_share", number(m.command_saturation_share)},
          {"rotor_saturated_share_limit", m.options.saturation_warning_share},
          {"rotor_chatter", !m.chattering_rotors.empty()},
          {"rotor_chatter_gap_s", m.options.chatter_gap_s},
          {"rotor_chatter_min_rehits", m.options.chatter_warning_rehits},
          {"rotors",
           {{"saturated_time_s", m.rotor_saturation_time_s},
            {"bound_rehits", m.rotor_bound_rehits},
            {"longest_rehit_run", m.rotor_longest_rehit_run},
            {"chattering", m.chattering_rotors}}}};
}

/// What the run was: the scenario, its controller, reference, seed, overrides, the build, the
/// caller's labels (a sweep's grid values).
nlohmann::ordered_json provenanceJson(
    const Scenario& sc, const RunOutput& out,
    const std::vector<std::pair<std::string, std::string>>& labels) {
  nlohmann::ordered_json j;
  j["scenario"] = sc.name;
  j["source"] = sc.source_path;
  j["controller"] = out.controller_name;
  j["controller_preset"] = sc.controller.preset;
  j["reference"] = std::string(toString(sc.reference.kind));
  j["seed"] = sc.setup.sim.seed;
  j["overrides"] = sc.overrides;
  if (!out.scenario_sha256.empty()) j["scenario_sha256"] = out.scenario_sha256;
  j["build"] = {{"slungsim_version", slungsimVersion()},
                {"git_revision", gitRevision()},
                {"build_type", buildType()},
                {"compiler", compilerId()},
                {"bullet_version", bulletVersion()},
                {"bullet_precision", "double"}};
  if (!labels.empty()) {
    nlohmann::ordered_json l;
    for (const auto& [key, value] : labels) l[key] = value;
    j["labels"] = l;
  }
  return j;
}

nlohmann::ordered_json ratesJson(const RateParams& rates) {
  return {{"physics_hz", rates.physics_rate_hz},
          {"control_hz", rates.controlRate_hz()},
          {"log_hz", rates.logRate_hz()},
          {"control_period_ticks", rates.control_period_ticks},
          {"log_period_ticks", rates.log_period_ticks}};
}

/// How the run ended and how long it took, as keys of `j`.
void addOutcome(nlohmann::ordered_json& j, const Scenario& sc, const RunOutput& out) {
  j["status"] = std::string(toString(out.result.status));
  j["message"] = out.result.message;
  j["simulated_time_s"] = out.result.t_end_s;
  j["duration_requested_s"] = sc.setup.sim.duration_s;
  j["ticks"] = out.result.ticks;
  j["wall_time_s"] = out.result.wall_time_s;
  j["real_time_factor"] = out.result.realTimeFactor();
}

/// The swing response to each abrupt stop of the reference.
nlohmann::ordered_json stopsJson(const std::vector<StopResponse>& stops) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const StopResponse& s : stops) {
    out.push_back({{"stop_time_s", number(s.stop_time_s)},
                   {"peak_alpha_rad", number(s.peak_alpha_rad)},
                   {"peak_time_s", number(s.peak_time_s)},
                   {"alpha_1s_after_peak_rad", number(s.alpha_after_peak_rad)},
                   {"settling_time_s", number(s.settling_time_s)},
                   {"peak_swing_rad", number(s.peak_swing_rad)},
                   {"swing_peak_time_s", number(s.swing_peak_time_s)},
                   {"swing_1s_after_peak_rad", number(s.swing_after_peak_rad)},
                   {"swing_settling_time_s", number(s.swing_settling_time_s)}});
  }
  return out;
}

nlohmann::ordered_json metricsJson(const Metrics& m) {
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
  addSwingMetrics(metrics, m);
  metrics["abrupt_stops"] = stopsJson(m.stops);
  return metrics;
}

/// Touchdowns of the vehicle and the load on the ground, with the limits they were held to.
nlohmann::ordered_json groundJson(const Scenario& sc, const RunOutput& out) {
  return {
      {"height_m", sc.setup.sim.ground.height_m},
      {"touchdowns", out.result.touchdown_count},
      {"first_touchdown_time_s", number(out.result.first_touchdown_time_s)},
      {"touchdown_speed_m_s", number(out.result.max_touchdown_speed_m_s)},
      {"touchdown_speed_limit_m_s", number(sc.setup.sim.limits.max_touchdown_speed_m_s)},
      {"load_touchdowns", out.result.load_touchdown_count},
      {"load_touchdown_speed_m_s", number(out.result.max_load_touchdown_speed_m_s)},
      {"load_touchdown_speed_limit_m_s", number(sc.setup.sim.limits.max_load_touchdown_speed_m_s)}};
}

/// The payload's kind and size; for a cable its tension, snatches and first taut time.
nlohmann::ordered_json payloadJson(const PayloadParams& payload, const RunOutput& out) {
  nlohmann::ordered_json p = {{"kind", payloadKindName(payload.kind)},
                              {"links", payloadLinkCount(payload)},
                              {"length_m", payloadLength_m(payload)},
                              {"mass_kg", payloadMass_kg(payload)}};
  if (payload.kind == PayloadKind::Cable) {
    p["stiffness_EA_N"] = payload.cable.stiffness_EA_N;
    p["max_tension_N"] = number(out.result.max_line_tension_N);
    p["max_tension_time_s"] = number(out.result.max_line_tension_time_s);
    p["snatches"] = out.result.line_snatch_count;
    p["first_taut_time_s"] = number(out.result.first_taut_time_s);
  }
  if (!out.controller_note.empty()) p["controller_note"] = out.controller_note;
  return p;
}

}  // namespace

namespace {

/// Every vehicle's rotor faults as scenario.yaml gives them, each with whether it took effect:
/// whether a physics tick the run stepped, at t_k = k dt >= at_s, came (the engine's rule,
/// engine/RotorFaults.hpp). Empty when no vehicle has one.
nlohmann::ordered_json faultsJson(const Scenario& sc, const RunOutput& out) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  const double last_step_s =
      static_cast<double>(out.result.ticks - 1) * sc.setup.sim.rates.physicsPeriod_s();
  for (std::size_t v = 0; v < sc.setup.vehicles.size(); ++v) {
    for (const RotorFault& f : sc.setup.vehicles[v].params.faults) {
      list.push_back({{"vehicle", v},
                      {"rotor", f.rotor},
                      {"at_s", f.at_s},
                      {"thrust_fraction", f.thrust_fraction},
                      {"took_effect", out.result.ticks > 0 && f.at_s <= last_step_s}});
    }
  }
  return list;
}

}  // namespace

std::string summaryJson(const Scenario& sc, const RunOutput& out,
                        const std::vector<std::pair<std::string, std::string>>& labels) {
  nlohmann::ordered_json j = provenanceJson(sc, out, labels);
  j["rates"] = ratesJson(sc.setup.sim.rates);
  addOutcome(j, sc, out);
  j["metrics"] = metricsJson(out.metrics);
  j["warnings"] = warningsJson(out);
  j["scene"] = sceneSummary(sc);      // for `render --from` (worlds/SceneSummary.hpp)
  if (sc.setup.sim.ground.enabled) {  // only then: worlds without a ground keep their summary
    j["ground"] = groundJson(sc, out);
  }
  if (sc.setup.payload.kind != PayloadKind::Rod) {  // only then: the rod worlds keep their summary
    j["payload"] = payloadJson(sc.setup.payload, out);
  }
  if (const nlohmann::ordered_json faults = faultsJson(sc, out); !faults.empty()) {
    j["rotor_faults"] = faults;  // only then: worlds without faults keep their summary
  }
  return j.dump(2) + "\n";
}

}  // namespace slungsim
