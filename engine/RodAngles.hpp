#pragma once
// The rod's world-frame angles (MODEL.md): with d the unit vector from hinge to mass, world W,
//   alpha = atan2(d_x, -d_z)  (from the down-vertical in world x-z, + toward +x),
//   beta  = atan2(d_y, -d_z)  (from the down-vertical in world y-z, + toward +y),
// and the hinge joint coordinates that realise requested angles and rates for a given vehicle
// attitude and body rate. Plain Eigen; the VehicleModel sets the solved coordinates in Bullet.
//
// Hinges (joint coordinates, relative to the vehicle body B): q_a about y_B, then (if enabled)
// q_b about the gimbal's x axis; d_B = Ry(q_a) Rx(q_b) (0, 0, -1).
//   - beta joint enabled: any (alpha, beta) in (-pi/2, pi/2)^2 and any rates are realised
//     exactly, except when the rod would lie along the body y axis (gimbal lock): rejected.
//   - beta joint disabled: the rod swings in the body x-z plane only, so beta is not a free
//     coordinate. initial.beta_rad and initial.beta_rate_rad_s must be 0 (rejected otherwise);
//     alpha and alpha_dot are realised exactly, and the world beta follows from the attitude
//     (nonzero when rolled). Rejected when no rod direction in that plane has the requested
//     alpha (e.g. yawed by 90 deg, the plane is world y-z and alpha is always 0).
// With the mechanical stop enabled, hinge angles beyond payload.alpha_limit_rad are rejected.

#include <Eigen/Core>

#include "engine/Params.hpp"

namespace slungsim {

/// Joint-space state of the payload hinges (relative to the vehicle body).
struct HingeState {
  double alpha_q_rad = 0.0, alpha_qd_rad_s = 0.0;  ///< rotation about body y (Bullet's sign)
  double beta_q_rad = 0.0, beta_qd_rad_s = 0.0;    ///< rotation about the gimbal x axis
};

/// World-frame rod angles and their time derivatives.
struct RodAngles {
  double alpha_rad = 0.0, alpha_rate_rad_s = 0.0;
  double beta_rad = 0.0, beta_rate_rad_s = 0.0;
};

/// Angles of the unit rod direction d_W and their rates from its derivative d_dot_W.
RodAngles rodAnglesOf(const Eigen::Vector3d& d_W, const Eigen::Vector3d& d_dot_W);

/// A direction and its time derivative, world frame.
struct LineDirection {
  Eigen::Vector3d d_W{0.0, 0.0, -1.0};  ///< unit
  Eigen::Vector3d d_dot_W = Eigen::Vector3d::Zero();
};

/// The straight payload's direction with the requested initial.alpha/beta and their rates, for
/// every kind: d = u/|u|, u = (tan alpha, tan beta, -1). Throws std::invalid_argument naming the
/// field for angles outside (-pi/2, pi/2) or non-finite rates.
LineDirection initialLineDirection(const InitialState& initial);

/// Hinge coordinates and rates giving the requested initial.alpha/beta (and rates) for the
/// vehicle attitude R_WB and angular velocity w_W [rad/s, world frame]. Throws
/// std::invalid_argument naming the fields when the request cannot be realised (see above).
HingeState hingeStateFor(const InitialState& initial, const PayloadParams& payload,
                         const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& w_W);

}  // namespace slungsim
