// Unit tests of the LQR design helpers (controllers/LqrDesign.*): model, ZOH, DARE.

#include "controllers/LqrDesign.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

namespace slungsim {
namespace {

TEST(LqrDesignTest, SlungModelHasTheRecoilSwingFrequency) {
  // GIVEN the linearised slung model, WHEN its eigenvalues are taken
  const LinearModel m = planarSlungLinearModel(0.6, 0.1, 0.2, 0.0075, 9.81);
  const Eigen::VectorXcd ev = m.A.eigenvalues();
  // THEN there is a pure oscillation at omega^2 = (g/l)(M+m)/M (MODEL.md), within 1e-9
  const double omega = std::sqrt(9.81 / 0.2 * 0.7 / 0.6);
  double max_imag = 0.0;
  for (const auto& e : ev) max_imag = std::max(max_imag, e.imag());
  EXPECT_NEAR(max_imag, omega, 1e-9);
  // AND a positive theta accelerates the vehicle forward, alpha > 0 pulls it forward too
  EXPECT_GT(m.A(4, 2), 0.0);
  EXPECT_GT(m.A(4, 3), 0.0);
  EXPECT_LT(m.A(7, 3), 0.0);
}

TEST(LqrDesignTest, ZohMatchesTheDoubleIntegrator) {
  // GIVEN xddot = u, WHEN discretised at dt, THEN A_d = [[1, dt], [0, 1]], B_d = [dt^2/2, dt]
  LinearModel c{Eigen::MatrixXd::Zero(2, 2), Eigen::MatrixXd::Zero(2, 1)};
  c.A(0, 1) = 1.0;
  c.B(1, 0) = 1.0;
  const double dt = 0.004;
  const LinearModel d = discretizeZoh(c, dt);
  EXPECT_NEAR(d.A(0, 1), dt, 1e-15);
  EXPECT_NEAR(d.B(0, 0), 0.5 * dt * dt, 1e-15);
  EXPECT_NEAR(d.B(1, 0), dt, 1e-15);
}

TEST(LqrDesignTest, DareResidualIsSmallAndLoopStable) {
  // GIVEN the slung model and diagonal weights
  const LinearModel m = planarSlungLinearModel(0.6, 0.1, 0.2, 0.0075, 9.81);
  Eigen::VectorXd q(8);
  q << 4, 4, 10, 1, 1, 1, 0.1, 0.1;
  const Eigen::MatrixXd Q = q.asDiagonal(), R = Eigen::Vector2d(1.0, 10.0).asDiagonal();
  // WHEN designed at 250 Hz
  const DiscreteLqr d = designDiscreteLqr(m, Q, R, 0.004);
  // THEN the relative DARE residual is below 1e-8, P is symmetric positive definite, and every
  //      closed-loop eigenvalue of A_d - B_d K is inside the unit circle
  EXPECT_LT(dareRelativeResidual(d.A_d, d.B_d, Q, R, d.P), 1e-8);
  EXPECT_LT((d.P - d.P.transpose()).norm(), 1e-9 * d.P.norm());
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(d.P).eigenvalues().minCoeff(), 0.0);
  const Eigen::VectorXcd ev = (d.A_d - d.B_d * d.K).eigenvalues();
  for (const auto& e : ev) EXPECT_LT(std::abs(e), 1.0);
  // AND the doubling converged quickly
  EXPECT_LE(d.iterations, 40);
}

TEST(LqrDesignTest, DareMatchesScalarClosedForm) {
  // GIVEN a scalar system x+ = a x + b u, the DARE is quadratic:
  //   b^2 P^2 + (r (1 - a^2) - q b^2) P - q r = 0
  const double a = 1.2, b = 0.5, q = 2.0, r = 3.0;
  const Eigen::MatrixXd P =
      solveDare(Eigen::MatrixXd::Constant(1, 1, a), Eigen::MatrixXd::Constant(1, 1, b),
                Eigen::MatrixXd::Constant(1, 1, q), Eigen::MatrixXd::Constant(1, 1, r));
  const double B = r * (1 - a * a) - q * b * b;
  const double expected = (-B + std::sqrt(B * B + 4 * b * b * q * r)) / (2 * b * b);
  EXPECT_NEAR(P(0, 0), expected, 1e-10 * expected);
}

TEST(LqrDesignTest, UnstabilisableSystemThrows) {
  // GIVEN an unstable mode that the input cannot reach, THEN the design throws
  LinearModel c{Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Zero(2, 1)};
  c.B(0, 0) = 1.0;  // the second state (unstable, e^t) is unreachable
  EXPECT_THROW(
      designDiscreteLqr(c, Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Identity(1, 1), 0.004),
      std::runtime_error);
}

}  // namespace
}  // namespace slungsim
