#pragma once
// Distributing a payload wrench into line forces (the cooperative team law's middle step; after
// Lee, Sreenath & Kumar, CDC 2013). Line i pulls the payload with mu_i (world frame, along the
// line toward its vehicle) at the arm r_i = R_WP attachment_P_m[i] from the CoM:
//
//   [ sum_i mu_i        ]   [ I    ...  I   ] [mu_1]   [F]
//   [ sum_i r_i x mu_i  ] = [ r^_1 ... r^_N ] [ .. ] = [M],   P = the 6 x 3N map.
//
// Minimum-norm solution, in closed form: with rbar = mean r_i and c_i = r_i - rbar,
//   mu_i = F / N + c^_i^T lambda,   A lambda = M - rbar x F,   A = sum_i c^_i c^_i^T
//        = sum_i (|c_i|^2 I - c_i c_i^T)   (the attachments' "inertia" about their centroid).
// This is P^T (P P^T)^-1 [F; M] exactly (the force part F/N is orthogonal to every sum-zero
// correction, and c^_i^T lambda = lambda x c_i sums to zero by itself), but it needs only a 3 x 3
// solve. Where A is singular (every c_i on one line: two attachments, or collinear ones; every
// attachment at the CoM: a point mass) A^-1 becomes the pseudo-inverse: the force is still made
// exactly and the moment about the line of the attachments (all of it, for a point mass) is
// dropped, because no line forces can make it. Example: a bar held at its two ends cannot be
// rolled about its own axis.
//
// Internal force: any nu projected onto the null space of P, nu - P^+ P nu, adds zero wrench.

#include <Eigen/Core>
#include <span>
#include <vector>

namespace slungsim {

/// mu_i for the wrench [F; M] (world frame; r_W[i] the arms, world frame, from the CoM); the
/// minimum-norm solution, the force made exactly and the moment as far as the arms allow.
std::vector<Eigen::Vector3d> distributeWrench(std::span<const Eigen::Vector3d> r_W,
                                              const Eigen::Vector3d& F_W_N,
                                              const Eigen::Vector3d& M_W_Nm);

/// nu projected onto the null space of P (the internal forces: zero net force and moment).
std::vector<Eigen::Vector3d> internalPart(std::span<const Eigen::Vector3d> r_W,
                                          std::span<const Eigen::Vector3d> nu_W_N);

/// The wrench the line forces make: (sum mu_i, sum r_i x mu_i).
struct Wrench {
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment_Nm = Eigen::Vector3d::Zero();
};
Wrench wrenchOf(std::span<const Eigen::Vector3d> r_W, std::span<const Eigen::Vector3d> mu_W_N);

/// The rank of A (0, 2 or 3): how many moment directions the attachments can make.
int momentRank(std::span<const Eigen::Vector3d> r_W);

}  // namespace slungsim
