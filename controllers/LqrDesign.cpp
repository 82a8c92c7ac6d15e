#include "controllers/LqrDesign.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>

namespace slungsim {

LinearModel planarSlungLinearModel(double M, double m, double l, double J, double g) {
  if (!(M > 0.0)) throw std::invalid_argument("plant.vehicle_mass_kg must be > 0");
  if (!(m > 0.0))
    throw std::invalid_argument("plant.payload_mass_kg must be > 0 for the slung model");
  if (!(l > 0.0)) throw std::invalid_argument("plant.rod_length_m must be > 0");
  if (!(J > 0.0)) throw std::invalid_argument("plant.inertia_B_kgm2 must be > 0");
  const double mt = M + m;
  Eigen::Matrix3d mass;
  mass << mt, 0.0, m * l, 0.0, mt, 0.0, m * l, 0.0, m * l * l;
  const Eigen::Matrix3d inv = mass.inverse();
  // Generalised-force columns: d/dtheta, d/dalpha, d/d(du).
  const Eigen::Vector3d f_theta(mt * g, 0.0, 0.0);
  const Eigen::Vector3d f_alpha(0.0, 0.0, -m * g * l);
  const Eigen::Vector3d f_du(0.0, 1.0, 0.0);
  LinearModel model;
  model.A = Eigen::MatrixXd::Zero(8, 8);
  model.B = Eigen::MatrixXd::Zero(8, 2);
  model.A.topRightCorner(4, 4).setIdentity();
  // Acceleration rows: 4 -> xddot, 5 -> zddot, 7 -> alphaddot; 6 -> thetaddot.
  const int acc_row[3] = {4, 5, 7};
  const Eigen::Vector3d a_theta = inv * f_theta, a_alpha = inv * f_alpha, a_du = inv * f_du;
  for (int i = 0; i < 3; ++i) {
    model.A(acc_row[i], 2) = a_theta(i);
    model.A(acc_row[i], 3) = a_alpha(i);
    model.B(acc_row[i], 0) = a_du(i);
  }
  model.B(6, 1) = 1.0 / J;
  return model;
}

LinearModel planarLumpedLinearModel(double mt, double J, double g) {
  if (!(mt > 0.0)) throw std::invalid_argument("plant total mass must be > 0");
  if (!(J > 0.0)) throw std::invalid_argument("plant.inertia_B_kgm2 must be > 0");
  LinearModel model;
  model.A = Eigen::MatrixXd::Zero(6, 6);
  model.B = Eigen::MatrixXd::Zero(6, 2);
  model.A.topRightCorner(3, 3).setIdentity();
  model.A(3, 2) = g;
  model.B(4, 0) = 1.0 / mt;
  model.B(5, 1) = 1.0 / J;
  return model;
}

LinearModel discretizeZoh(const LinearModel& c, double dt_s) {
  if (!(dt_s > 0.0)) throw std::invalid_argument("plant.control_period_s must be > 0");
  const Eigen::Index n = c.A.rows(), p = c.B.cols();
  Eigen::MatrixXd aug = Eigen::MatrixXd::Zero(n + p, n + p);
  aug.topLeftCorner(n, n) = c.A * dt_s;
  aug.topRightCorner(n, p) = c.B * dt_s;
  const Eigen::MatrixXd e = aug.exp();
  return {e.topLeftCorner(n, n), e.topRightCorner(n, p)};
}

double dareRelativeResidual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                            const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                            const Eigen::MatrixXd& P) {
  const Eigen::MatrixXd S = R + B.transpose() * P * B;
  const Eigen::MatrixXd BtPA = B.transpose() * P * A;
  const Eigen::MatrixXd res =
      Q + A.transpose() * P * A - BtPA.transpose() * S.ldlt().solve(BtPA) - P;
  return res.norm() / std::max(P.norm(), 1e-300);
}

Eigen::MatrixXd solveDare(const Eigen::MatrixXd& A0, const Eigen::MatrixXd& B,
                          const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R, int* iterations) {
  const Eigen::Index n = A0.rows();
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd A = A0;
  Eigen::MatrixXd G = B * R.ldlt().solve(B.transpose());
  Eigen::MatrixXd H = Q;
  constexpr int kMaxIterations = 100;
  constexpr double kTolerance = 1e-14;
  for (int it = 1; it <= kMaxIterations; ++it) {
    const Eigen::PartialPivLU<Eigen::MatrixXd> W(I + G * H);
    const Eigen::MatrixXd WiA = W.solve(A);
    const Eigen::MatrixXd WiG = W.solve(G);
    const Eigen::MatrixXd H_next = H + A.transpose() * H * WiA;
    G = G + A * WiG * A.transpose();
    A = A * WiA;
    const double change = (H_next - H).norm();
    H = 0.5 * (H_next + H_next.transpose());
    if (!H.allFinite()) break;
    if (change <= kTolerance * H.norm()) {
      if (iterations != nullptr) *iterations = it;
      return H;
    }
  }
  throw std::runtime_error("DARE doubling iteration did not converge in " +
                           std::to_string(kMaxIterations) +
                           " iterations (is (A, B) stabilisable and (A, Q) detectable?)");
}

DiscreteLqr designDiscreteLqr(const LinearModel& c, const Eigen::MatrixXd& Q,
                              const Eigen::MatrixXd& R, double dt_s) {
  const Eigen::Index n = c.A.rows(), p = c.B.cols();
  if (Q.rows() != n || Q.cols() != n) throw std::invalid_argument("LQR Q has the wrong size");
  if (R.rows() != p || R.cols() != p) throw std::invalid_argument("LQR R has the wrong size");
  if (!Q.allFinite() || Q.diagonal().minCoeff() < 0.0) {
    throw std::invalid_argument("LQR Q weights must be finite and >= 0");
  }
  if (!R.allFinite() || !(R.diagonal().minCoeff() > 0.0)) {
    throw std::invalid_argument("LQR R weights must be finite and > 0");
  }
  DiscreteLqr d;
  const LinearModel disc = discretizeZoh(c, dt_s);
  d.A_d = disc.A;
  d.B_d = disc.B;
  d.Q = Q;
  d.R = R;
  d.P = solveDare(d.A_d, d.B_d, Q, R, &d.iterations);
  const Eigen::MatrixXd S = R + d.B_d.transpose() * d.P * d.B_d;
  d.K = S.ldlt().solve(d.B_d.transpose() * d.P * d.A_d);
  d.relative_residual = dareRelativeResidual(d.A_d, d.B_d, Q, R, d.P);
  d.spectral_radius = (d.A_d - d.B_d * d.K).eigenvalues().cwiseAbs().maxCoeff();
  if (!(d.relative_residual < 1e-9)) {
    throw std::runtime_error("DARE residual too large: " + std::to_string(d.relative_residual));
  }
  if (!(d.spectral_radius < 1.0)) {
    throw std::runtime_error("LQR closed loop not stable: spectral radius " +
                             std::to_string(d.spectral_radius));
  }
  return d;
}

}  // namespace slungsim
