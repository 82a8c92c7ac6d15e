#pragma once
// Cooperative geometric team law, in the spirit of Lee, Sreenath & Kumar, "Geometric control of
// cooperating multiple quadrotor UAVs with a suspended payload" (CDC 2013) and RotorTM's
// cooperative controller (our own formulation; equations and choices in controllers/README.md):
//
//  1. payload wrench:  F = m_0 (a_d + g e_z - kp e_p - kd e_v),
//                      M = R J (-kp_R e_R - kd_R w_P) + R (w_P x J w_P),
//     e_R = 1/2 vee(R_d^T R - R^T R_d), R_d = R_z(yaw_ref) (level);
//  2. line forces:     mu = P^+ [F; M] (controllers/WrenchDistribution.hpp) + an internal force
//     that tilts each line outward by splay_angle_rad (projected onto the null space of P);
//  3. per vehicle:     d_d = -mu/|mu|; e_d = d x (d x d_d) (= the part of d - d_d across d);
//     f = t (-d) + m_i (a_i + g e_z) + m_i L_i (kp_line e_d + kd_line d') + m_i L_i |d'|^2 d,
//     t = max(0, -mu . d), a_i = F/m_0 - g e_z + R (w_dot_d x a_i + w x (w x a_i)) (the
//     attachment's acceleration asked for, w_dot_d = -kp_R e_R - kd_R w_P), with the tilt of f
//     limited to max_tilt_rad;
//  4. attitude:        b3_d = f/|f|, heading from the reference yaw, tau = J (-kp_att e_R -
//     kd_att w_B) + w_B x J w_B, clamped per axis to the PlantModel's max_torque_B_Nm;
//     thrust_N = f . b3 (the measured body z), clamped to [0, max_thrust_N].
// Swing feedback (the team analogue of the paper's alpha feedback; off at 0): the common-mode
// swing sigma = mean_i horizontal(d_i - d0_i) (d0_i: the line's direction in the static
// equilibrium at the current attitude) shifts the payload reference as alpha does the vehicle's:
//   p_d = p_ref + k_s int(sigma), v_d = v_ref + k_s sigma, a_d = a_ref + k_s sigma'.
// Non-finite input: the payload's or the reference's -> every vehicle gets its hover fail-safe;
// one vehicle's -> that vehicle does.

#include <vector>

#include "controllers/TeamController.hpp"

namespace slungsim {

struct CooperativeGeometricGains {
  double kp_pos_1_s2 = 4.0;                  ///< payload position (acceleration per metre)
  double kd_vel_1_s = 4.0;                   ///< payload velocity: double pole at -2 1/s
  double kp_att_payload_1_s2 = 9.0;          ///< payload attitude (angular acceleration per rad)
  double kd_rate_payload_1_s = 6.0;          ///< payload rate: double pole at -3 1/s
  double kp_line_1_s2 = 64.0;                ///< line direction (per unit direction error)
  double kd_line_1_s = 16.0;                 ///< line direction rate: double pole at -8 1/s
  double kp_att_1_s2 = 400.0;                ///< vehicle attitude
  double kd_rate_1_s = 40.0;                 ///< vehicle rate: double pole at -20 1/s
  double splay_angle_rad = 0.0;              ///< lines tilted outward by this at rest (0: plumb)
  double swing_feedback_m_s_rad = 0.0;       ///< k_s; 0 = without swing feedback
  double max_tilt_rad = 0.7853981633974483;  ///< limit on each thrust vector's tilt
};

class CooperativeGeometricTeam final : public TeamController {
 public:
  /// Throws std::invalid_argument for a bad plant (checkTeamPlant) or gains.
  CooperativeGeometricTeam(const TeamPlantModel& plant, const CooperativeGeometricGains& gains);
  void update(std::span<const Observation> vehicles, const TeamPayloadState& payload,
              const Reference& payload_reference, std::span<Command> commands) override;
  void reset() override;
  std::string_view name() const override { return "cooperative-geometric"; }
  std::unique_ptr<TeamController> clone() const override {
    return std::make_unique<CooperativeGeometricTeam>(*this);
  }

  const CooperativeGeometricGains& gains() const { return gains_; }
  /// Diagnostics of the last update (tests, telemetry): the payload wrench asked for (world
  /// frame), the line forces mu_i on the payload (internal part included), each vehicle's thrust
  /// vector f_i, and the swing sigma with its integral.
  const Eigen::Vector3d& lastForce_W_N() const { return last_F_W_N_; }
  const Eigen::Vector3d& lastMoment_W_Nm() const { return last_M_W_Nm_; }
  const std::vector<Eigen::Vector3d>& lastLineForces_W_N() const { return last_mu_W_N_; }
  const std::vector<Eigen::Vector3d>& lastThrustVectors_W_N() const { return last_f_W_N_; }
  const Eigen::Vector3d& lastSwing_rad() const { return last_swing_rad_; }
  const Eigen::Vector3d& swingIntegral_rad_s() const { return swing_integral_rad_s_; }

  /// Step 2 alone: the line forces for the wrench [F; M] at payload attitude R_WP (minimum-norm
  /// distribution plus the splay's internal force).
  std::vector<Eigen::Vector3d> lineForces_W_N(const Eigen::Matrix3d& R_WP,
                                              const Eigen::Vector3d& F_W_N,
                                              const Eigen::Vector3d& M_W_Nm) const;

 private:
  Reference swingShiftedReference(const TeamPayloadState& payload, const Eigen::Matrix3d& R_WP,
                                  const Reference& reference);
  void payloadWrench(const TeamPayloadState& payload, const Eigen::Matrix3d& R_WP,
                     const Reference& desired);
  Command vehicleCommand(std::size_t i, const Observation& o, const TeamPayloadState& payload,
                         const Eigen::Vector3d& a_att_W, double yaw_ref_rad);

  TeamPlantModel plant_;
  CooperativeGeometricGains gains_;
  // State (cleared by reset()).
  Eigen::Vector3d swing_integral_rad_s_ = Eigen::Vector3d::Zero();
  // Diagnostics of the last update.
  Eigen::Vector3d last_F_W_N_ = Eigen::Vector3d::Zero(), last_M_W_Nm_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d last_swing_rad_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d last_w_dot_P_ = Eigen::Vector3d::Zero();  ///< angular acceleration asked for
  std::vector<Eigen::Vector3d> last_mu_W_N_, last_f_W_N_;
};

/// The outward horizontal direction of line i's splay (world frame): the horizontal part of
/// r_i - mean(r), normalised; where that is shorter than 1 mm (a point mass: every attachment at
/// the CoM) the evenly spread R_z(yaw of R_WP) (cos 2 pi i/N, sin 2 pi i/N, 0).
Eigen::Vector3d splayDirection_W(std::span<const Eigen::Vector3d> r_W, std::size_t i,
                                 const Eigen::Matrix3d& R_WP);

}  // namespace slungsim
