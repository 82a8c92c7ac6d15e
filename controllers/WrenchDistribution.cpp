#include "controllers/WrenchDistribution.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

namespace slungsim {
namespace {

/// Eigenvalues of A below this fraction of its largest are treated as zero (the pseudo-inverse).
/// Round-off leaves a zero eigenvalue at ~1e-16 of the largest; a genuine direction that weak
/// would need line forces 1e9 times the wrench.
constexpr double kRelativeRankTolerance = 1e-9;

struct CentredArms {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> c;
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
};

CentredArms centredArms(std::span<const Eigen::Vector3d> r_W) {
  CentredArms arms;
  for (const Eigen::Vector3d& r : r_W) arms.mean += r;
  arms.mean /= static_cast<double>(r_W.size());
  for (const Eigen::Vector3d& r : r_W) {
    const Eigen::Vector3d c = r - arms.mean;
    arms.c.push_back(c);
    arms.A += c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose();
  }
  return arms;
}

/// A^+ b by the eigen-decomposition of the symmetric A, and the rank it used.
Eigen::Vector3d pseudoSolve(const Eigen::Matrix3d& A, const Eigen::Vector3d& b, int* rank) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(A);
  const Eigen::Vector3d& values = eig.eigenvalues();
  const double tolerance = kRelativeRankTolerance * values.cwiseAbs().maxCoeff();
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  int used = 0;
  for (int k = 0; k < 3; ++k) {
    if (values(k) > tolerance && values(k) > 0.0) {
      const Eigen::Vector3d v = eig.eigenvectors().col(k);
      x += v * (v.dot(b) / values(k));
      ++used;
    }
  }
  if (rank != nullptr) *rank = used;
  return x;
}

}  // namespace

std::vector<Eigen::Vector3d> distributeWrench(std::span<const Eigen::Vector3d> r_W,
                                              const Eigen::Vector3d& F_W_N,
                                              const Eigen::Vector3d& M_W_Nm) {
  if (r_W.empty()) return {};
  const CentredArms arms = centredArms(r_W);
  const Eigen::Vector3d lambda =
      pseudoSolve(arms.A, M_W_Nm - arms.mean.cross(F_W_N), /*rank=*/nullptr);
  const Eigen::Vector3d share = F_W_N / static_cast<double>(r_W.size());
  std::vector<Eigen::Vector3d> mu;
  mu.reserve(r_W.size());
  for (const Eigen::Vector3d& c : arms.c) mu.push_back(share + lambda.cross(c));
  return mu;
}

std::vector<Eigen::Vector3d> internalPart(std::span<const Eigen::Vector3d> r_W,
                                          std::span<const Eigen::Vector3d> nu_W_N) {
  const Wrench w = wrenchOf(r_W, nu_W_N);
  const std::vector<Eigen::Vector3d> made = distributeWrench(r_W, w.force_N, w.moment_Nm);
  std::vector<Eigen::Vector3d> internal(nu_W_N.begin(), nu_W_N.end());
  for (std::size_t i = 0; i < internal.size(); ++i) internal[i] -= made[i];
  return internal;
}

Wrench wrenchOf(std::span<const Eigen::Vector3d> r_W, std::span<const Eigen::Vector3d> mu_W_N) {
  Wrench w;
  for (std::size_t i = 0; i < r_W.size() && i < mu_W_N.size(); ++i) {
    w.force_N += mu_W_N[i];
    w.moment_Nm += r_W[i].cross(mu_W_N[i]);
  }
  return w;
}

int momentRank(std::span<const Eigen::Vector3d> r_W) {
  if (r_W.empty()) return 0;
  int rank = 0;
  (void)pseudoSolve(centredArms(r_W).A, Eigen::Vector3d::Zero(), &rank);
  return rank;
}

}  // namespace slungsim
