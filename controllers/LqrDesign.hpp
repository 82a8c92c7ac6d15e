#pragma once
// Discrete-time LQR design for the linearised planar slung-load model about hover.
//
// Continuous models (small angles about hover u0 = (M+m) g, theta = alpha = 0):
//  * slung: state (e_x, e_z, theta, alpha, e_xdot, e_zdot, thetadot, alphadot), input (du, tau).
//    The (x, z, alpha) mass matrix at alpha = 0 is [[M+m, 0, m l], [0, M+m, 0], [m l, 0, m l^2]]
//    with generalised forces ((M+m) g theta, du, -m g l alpha); J thetaddot = tau.
//  * lumped: payload lumped into the vehicle (M+m at the CoM), state
//    (e_x, e_z, theta, e_xdot, e_zdot, thetadot): xddot = g theta, zddot = du/(M+m).
// The gain is the discrete LQR of the zero-order-hold model at the control period:
// A_d = exp(A dt), B_d = int_0^dt exp(A s) ds B (one matrix exponential of the augmented
// [[A, B], [0, 0]] dt, Eigen unsupported MatrixFunctions), and the DARE
//   P = Q + A_d' P A_d - A_d' P B_d (R + B_d' P B_d)^-1 B_d' P A_d
// solved by the structure-preserving doubling iteration (quadratically convergent fixed-point
// iteration of the DARE), checked for convergence, residual and closed-loop stability; any failure
// throws std::runtime_error.

#include <Eigen/Dense>

namespace slungsim {

struct LinearModel {
  Eigen::MatrixXd A, B;
};

/// Linearised planar slung-load model (8 states, inputs du [N], tau [N m]).
LinearModel planarSlungLinearModel(double vehicle_mass_kg, double payload_mass_kg,
                                   double rod_length_m, double pitch_inertia_kgm2,
                                   double gravity_m_s2);
/// Same vehicle with the payload lumped at the CoM (6 states).
LinearModel planarLumpedLinearModel(double total_mass_kg, double pitch_inertia_kgm2,
                                    double gravity_m_s2);

struct DiscreteLqr {
  Eigen::MatrixXd A_d, B_d;  ///< ZOH-discretised model
  Eigen::MatrixXd Q, R;
  Eigen::MatrixXd P;   ///< stabilising DARE solution
  Eigen::MatrixXd K;   ///< u = -K x
  int iterations = 0;  ///< doubling iterations used
  double relative_residual = 0.0;
  double spectral_radius = 0.0;  ///< of A_d - B_d K
};

/// ZOH discretisation: (A_d, B_d).
LinearModel discretizeZoh(const LinearModel& continuous, double dt_s);
/// ||Q + A'PA - A'PB(R+B'PB)^-1 B'PA - P||_F / max(||P||_F, 1e-300).
double dareRelativeResidual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                            const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                            const Eigen::MatrixXd& P);
/// Solves the DARE for (A, B, Q, R); throws std::runtime_error on failure.
Eigen::MatrixXd solveDare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                          const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                          int* iterations = nullptr);
/// Full design; Q must be symmetric positive semidefinite, R positive definite.
DiscreteLqr designDiscreteLqr(const LinearModel& continuous, const Eigen::MatrixXd& Q,
                              const Eigen::MatrixXd& R, double dt_s);

}  // namespace slungsim
