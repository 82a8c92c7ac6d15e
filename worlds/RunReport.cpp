#include "worlds/RunReport.hpp"

#include <cmath>
#include <sstream>

#include "worlds/YamlSection.hpp"

namespace slungsim {
namespace {

/// Six significant digits, as every loader message prints numbers.
std::string num(double v) {
  return numberText(v);
}

/// "settles after 18.06 s" (from the start), "settles 3.06 s after the stop", "never settles".
std::string settles(double t_s, const std::string& from) {
  if (!std::isfinite(t_s)) return "never settles";
  return from.empty() ? "settles after " + num(t_s) + " s" : "settles " + num(t_s) + " s " + from;
}

std::string envelope(const std::optional<double>& v) {
  return v ? num(*v) + " rad" : "n/a (the run ends first)";
}

std::string rotorList(const std::vector<int>& rotors, const std::vector<int>& rehits) {
  std::string list;
  for (std::size_t i = 0; i < rotors.size(); ++i) {
    list += (i ? ", " : "") + std::to_string(rotors[i]) + " (" +
            std::to_string(rehits[rotors[i] - 1]) + " times)";
  }
  return list;
}

void printWarnings(std::ostream& o, const RunOutput& out) {
  const Metrics& m = out.metrics;
  if (out.result.controller_failsafe_count > 0) {
    o << "warning: the controller fell back to its fail-safe (hover thrust, no torque) on "
      << "non-finite input at " << out.result.controller_failsafe_count
      << " control updates, first at t = " << out.result.first_failsafe_time_s << " s\n";
  }
  if (m.saturation_warning) {
    o << "warning: a rotor was commanded to its thrust bound (0 or max) for "
      << num(m.command_saturation_time_s) << " s of " << num(m.duration_s) << " s ("
      << num(std::round(1000.0 * m.command_saturation_share) / 10.0) << " %, more than "
      << num(100.0 * m.options.saturation_warning_share)
      << " %): the response is limited by the actuators\n";
  }
  if (!m.chattering_rotors.empty()) {
    o << "warning: rotor" << (m.chattering_rotors.size() > 1 ? "s " : " ")
      << rotorList(m.chattering_rotors, m.rotor_longest_rehit_run)
      << " in a row went back to a thrust bound within " << num(m.options.chatter_gap_s)
      << " s of leaving it (chatter: a limit cycle of the actuators, not of the swing)\n";
  }
}

}  // namespace

std::string runReportText(const Scenario& sc, const RunOutput& out) {
  const auto& r = sc.setup.sim.rates;
  const Metrics& m = out.metrics;
  std::ostringstream o;
  o << "scenario " << sc.name << " | controller " << out.controller_name
    << (sc.controller.preset.empty() ? "" : " (" + sc.controller.preset + ")") << " | physics "
    << r.physics_rate_hz << " Hz, control " << r.controlRate_hz() << " Hz, log " << r.logRate_hz()
    << " Hz\n"
    << (out.controller_note.empty() ? "" : "note: " + out.controller_note + "\n") << "status "
    << toString(out.result.status)
    << (out.result.message.empty() ? "" : " (" + out.result.message + ")") << " | "
    << out.result.t_end_s << " s simulated in " << out.result.wall_time_s << " s ("
    << out.result.realTimeFactor() << "x real time)\n";
  const double threshold = m.options.settle_threshold_rad;
  o << "final position (" << m.final_position_W_m.x() << ", " << m.final_position_W_m.y() << ", "
    << m.final_position_W_m.z() << ") m | alpha peak " << m.alpha_peak_rad << " rad, rms "
    << m.alpha_rms_rad << " rad, " << settles(m.alpha_settling_time_s, "") << " (<"
    << num(threshold) << " rad)\n";
  if (m.beta_peak_rad > kLateralSwingShown_rad) {
    o << "lateral swing | beta peak " << m.beta_peak_rad << " rad, "
      << settles(m.beta_settling_time_s, "") << " | swing peak " << m.swing_peak_rad << " rad at "
      << m.swing_peak_time_s << " s, " << settles(m.swing_settling_time_s, "") << "\n";
  }
  for (const StopResponse& s : m.stops) {
    o << "stop at " << s.stop_time_s << " s | alpha peak " << s.peak_alpha_rad << " rad at "
      << s.peak_time_s << " s, 1 s later " << envelope(s.alpha_after_peak_rad) << ", "
      << settles(s.settling_time_s, "after the stop");
    if (m.beta_peak_rad > kLateralSwingShown_rad) {
      o << " | swing peak " << s.peak_swing_rad << " rad, "
        << settles(s.swing_settling_time_s, "after the stop");
    }
    o << "\n";
  }
  printWarnings(o, out);
  return o.str();
}

}  // namespace slungsim
