#pragma once
// The comparison law of Salazar et al. 2024, Section 3.4 (their reference [37]), restated in
// docs/MODEL.md. No alpha feedback: the swing is treated as a perturbation.
//
//   gamma_a = (thetadot + c_v e_xdot) + lambda_a (theta + c_p e_x),   e_x = x - x_d
//   V_aux   = -k_a |gamma_a|^(1/2) sign(gamma_a) - k_a gamma_a
//   tau     = J_y [ -lambda_a (thetadot + c_v e_xdot) + V_aux ]
//
// Choices where the paper is ambiguous (see also docs in the .cpp and the lead's report):
//  * Sign: e_x = x - x_d. With theta > 0 accelerating toward +x, the surface drives
//    theta -> -c_p e_x, i.e. a vehicle behind its target (e_x < 0) pitches forward. The opposite
//    sign (x_d - x) makes hover unstable.
//  * Inertia: the law is written for a unit-inertia double integrator (thetaddot = tau), so that
//    -lambda_a(thetadot + ...) cancels the surface's own derivative; we multiply by J_y
//    (inertia_scaled = true). inertia_scaled = false applies the literal expression as N m.
//  * Weights c_p, c_v: with the literal c_p = c_v = 1, and the small-angle vehicle model
//    e_xddot = g theta, gamma_a = 0 gives (s + lambda_a)(s^2 + g) e_x = 0: the sliding surface
//    itself has poles at +-j sqrt(g), so the position oscillates forever (and the reaching
//    dynamics make it slowly unstable). Hurwitz needs c_v > c_p. Defaults place the surface
//    polynomial s^3 + lambda_a s^2 + g c_v s + lambda_a g c_p at (s + 3)(s^2 + 2*0.9*1.2 s + 1.44).
//    The preset "paper-literal" sets c_p = c_v = 1.
// Vertical axis: the paper's vertical sliding-mode law (SlidingModeLaws.hpp, shared with
// SlidingModeController). Lateral axis: the sliding-mode structure without beta feedback; yaw: PD.

#include "controllers/Controller.hpp"

namespace slungsim {

struct ComparisonGains {
  // Longitudinal / pitch ([37] as restated in MODEL.md).
  double lambda_a_1_s = 5.16;              ///< surface slope lambda_a
  double k_a_1_s = 20.0;                   ///< reaching gain k_a (same value on both terms)
  double position_weight_rad_m = 0.0853;   ///< c_p (paper-literal: 1)
  double velocity_weight_rad_s_m = 0.807;  ///< c_v (paper-literal: 1)
  bool inertia_scaled = true;              ///< tau = J_y * (law); false: the law in N m
  // Vertical (paper 2.3), identical to the sliding-mode controller.
  double k_z_N = 0.44;
  double lambda_z_1_s = 1.0;
  bool vertical_rate_scaled_by_mass = false;
  // Lateral, sliding-mode structure (no beta feedback).
  double k_y_m_s2 = 0.89;
  double lambda_y_1_s = 1.0;
  double k_tau_roll_Nm = 1.53;
  double lambda_phi_1_s = 20.0;
  // Yaw hold.
  double kp_yaw_Nm_rad = 0.2;
  double kd_yaw_Nm_s_rad = 0.05;
  double max_tilt_rad = 0.7853981633974483;  ///< desired-roll clamp and thrust tilt compensation
};

class ComparisonController final : public Controller {
 public:
  ComparisonController(const PlantModel& plant, const ComparisonGains& gains);
  Command update(const Observation& observation, const Reference& reference) override;
  void reset() override { last_gamma_a_rad_s_ = 0.0; }
  std::string_view name() const override { return "comparison-37"; }
  std::unique_ptr<Controller> clone() const override {
    return std::make_unique<ComparisonController>(*this);
  }

  const ComparisonGains& gains() const { return gains_; }
  /// gamma_a at the last update (diagnostics).
  double lastSurface_rad_s() const { return last_gamma_a_rad_s_; }

 private:
  PlantModel plant_;
  ComparisonGains gains_;
  double last_gamma_a_rad_s_ = 0.0;  ///< diagnostics only; the law itself is static
};

}  // namespace slungsim
