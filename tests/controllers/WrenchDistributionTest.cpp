// WrenchDistribution: the line forces make the payload wrench asked for, the minimum-norm
// solution equals P^T (P P^T)^-1 [F; M] computed independently here, and the internal part adds
// no wrench.
//
// Tolerance: the values are O(1-10) (N, N m, m); each mu_i comes from a 3 x 3 symmetric eigen
// solve and O(N) sums, whose round-off is ~kappa(A) * 1e-16 * |w| with kappa(A) < 1e4 for the
// random arms below: ~1e-11 at worst. The bound 1e-9 is a hundred times that, and a dropped or
// wrong term is O(1).

#include "controllers/WrenchDistribution.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

namespace slungsim {
namespace {

constexpr double kTol = 1e-9;

struct Case {
  std::vector<Eigen::Vector3d> r;
  Eigen::Vector3d F, M;
};

Eigen::Vector3d uniform(std::mt19937& rng, double a) {
  std::uniform_real_distribution<double> u(-a, a);
  return {u(rng), u(rng), u(rng)};
}

Case randomCase(std::mt19937& rng, std::size_t n) {
  const Eigen::Quaterniond q =
      Eigen::Quaterniond(
          Eigen::Vector4d(uniform(rng, 1.0).x(), uniform(rng, 1.0).y(), uniform(rng, 1.0).z(), 0.5))
          .normalized();
  Case c;
  for (std::size_t i = 0; i < n; ++i) c.r.push_back(q * uniform(rng, 0.5));
  c.F = uniform(rng, 5.0) + Eigen::Vector3d(0.0, 0.0, 10.0);
  c.M = uniform(rng, 1.0);
  return c;
}

Eigen::Matrix3d hat(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

/// P^T (P P^T)^-1 [F; M] with the 6 x 3N matrix P written out (the reference).
std::vector<Eigen::Vector3d> minimumNormByP(const Case& c) {
  const int n = static_cast<int>(c.r.size());
  Eigen::MatrixXd P(6, 3 * n);
  for (int i = 0; i < n; ++i) {
    P.block<3, 3>(0, 3 * i).setIdentity();
    P.block<3, 3>(3, 3 * i) = hat(c.r[i]);
  }
  Eigen::VectorXd w(6);
  w << c.F, c.M;
  const Eigen::VectorXd mu = P.transpose() * (P * P.transpose()).fullPivLu().solve(w);
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i < n; ++i) out.push_back(mu.segment<3>(3 * i));
  return out;
}

TEST(WrenchDistribution, MakesTheWrenchExactlyAndIsTheMinimumNormSolution) {
  std::mt19937 rng(19);
  for (std::size_t n : {3u, 4u, 6u}) {
    for (int trial = 0; trial < 50; ++trial) {
      const Case c = randomCase(rng, n);
      const std::vector<Eigen::Vector3d> mu = distributeWrench(c.r, c.F, c.M);
      const Wrench w = wrenchOf(c.r, mu);
      EXPECT_LT((w.force_N - c.F).norm(), kTol) << n << " lines, trial " << trial;
      EXPECT_LT((w.moment_Nm - c.M).norm(), kTol) << n << " lines, trial " << trial;
      const std::vector<Eigen::Vector3d> reference = minimumNormByP(c);
      for (std::size_t i = 0; i < n; ++i) EXPECT_LT((mu[i] - reference[i]).norm(), kTol);
      EXPECT_EQ(momentRank(c.r), 3);
    }
  }
}

TEST(WrenchDistribution, TwoLinesMakeTheForceAndEveryMomentButTheOneAboutTheirAxis) {
  // GIVEN two attachments (a bar): no line forces can make a moment about the line through them.
  // THEN the force is exact and the moment misses exactly its part about that axis (after the
  // force's own moment about the attachments' centroid rbar is taken out).
  std::mt19937 rng(2);
  for (int trial = 0; trial < 50; ++trial) {
    const Case c = randomCase(rng, 2);
    const std::vector<Eigen::Vector3d> mu = distributeWrench(c.r, c.F, c.M);
    const Wrench w = wrenchOf(c.r, mu);
    EXPECT_LT((w.force_N - c.F).norm(), kTol);
    const Eigen::Vector3d axis = (c.r[1] - c.r[0]).normalized();
    const Eigen::Vector3d rbar = 0.5 * (c.r[0] + c.r[1]);
    const Eigen::Vector3d expected_miss = -axis * axis.dot(c.M - rbar.cross(c.F));
    EXPECT_LT((w.moment_Nm - c.M - expected_miss).norm(), kTol) << "trial " << trial;
    EXPECT_EQ(momentRank(c.r), 2);
  }
}

TEST(WrenchDistribution, APointMassSharesTheForceEquallyAndMakesNoMoment) {
  const std::vector<Eigen::Vector3d> r(4, Eigen::Vector3d::Zero());
  const Eigen::Vector3d F(1.0, -2.0, 9.0);
  const std::vector<Eigen::Vector3d> mu = distributeWrench(r, F, Eigen::Vector3d(1.0, 1.0, 1.0));
  for (const Eigen::Vector3d& m : mu) EXPECT_LT((m - F / 4.0).norm(), kTol);
  EXPECT_EQ(momentRank(r), 0);
}

TEST(WrenchDistribution, TheInternalPartAddsNoWrenchAndIsOrthogonalToTheMinimumNormForces) {
  std::mt19937 rng(6);
  for (std::size_t n : {2u, 3u, 4u, 6u}) {
    for (int trial = 0; trial < 20; ++trial) {
      const Case c = randomCase(rng, n);
      std::vector<Eigen::Vector3d> nu;
      for (std::size_t i = 0; i < n; ++i) nu.push_back(uniform(rng, 3.0));
      const std::vector<Eigen::Vector3d> internal = internalPart(c.r, nu);
      const Wrench w = wrenchOf(c.r, internal);
      EXPECT_LT(w.force_N.norm(), kTol) << n << " lines";
      EXPECT_LT(w.moment_Nm.norm(), kTol) << n << " lines";
      // A projection: applying it twice changes nothing; and the minimum-norm forces lie in the
      // range of P^T, orthogonal to every internal force.
      const std::vector<Eigen::Vector3d> twice = internalPart(c.r, internal);
      const std::vector<Eigen::Vector3d> mu = distributeWrench(c.r, c.F, c.M);
      double dot = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        EXPECT_LT((twice[i] - internal[i]).norm(), kTol);
        dot += mu[i].dot(internal[i]);
      }
      EXPECT_LT(std::abs(dot), kTol) << n << " lines";
    }
  }
}

}  // namespace
}  // namespace slungsim
