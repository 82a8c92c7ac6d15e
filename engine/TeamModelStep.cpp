// The team's step (engine/TeamModel.hpp): forces, the articulated-body algorithm, and the lines'
// limits solved together.
#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/TeamModelBullet.hpp"

namespace slungsim {

using namespace team_bullet;

namespace {

constexpr int kMaxActiveSetIterations = 64;
// The lines' problem is small: matrices of at most kMaxLines rows live on the stack.
using LineMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, TeamModel::kMaxLines,
                                 TeamModel::kMaxLines>;
using LineVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, TeamModel::kMaxLines, 1>;
constexpr int kGaussSeidelSweeps = 10000;  // the fallback only (never needed so far)

/// The rows' complementarity problem (TeamModel::solveLineLimits) by an active set, starting from
/// the rows `at` a bound (-1 lower, +1 upper, 0 free); a projected Gauss-Seidel finishes it should
/// the active set cycle.
LineVector solveActiveSet(const LineMatrix& K, const LineVector& v_free,
                          const std::vector<double>& lo, const std::vector<double>& hi,
                          std::vector<int>& at, std::vector<std::size_t>& active) {
  const std::size_t n = at.size();
  LineVector mu = LineVector::Zero(n);
  bool solved = false;
  for (int iteration = 0; iteration < kMaxActiveSetIterations && !solved; ++iteration) {
    active.clear();
    for (std::size_t i = 0; i < n; ++i) {
      if (at[i] != 0) active.push_back(i);
    }
    mu.setZero();
    if (!active.empty()) {
      LineMatrix K_aa(active.size(), active.size());
      LineVector rhs(active.size());
      for (std::size_t a = 0; a < active.size(); ++a) {
        const std::size_t i = active[a];
        rhs[a] = (at[i] > 0 ? hi[i] : lo[i]) - v_free[i];
        for (std::size_t c = 0; c < active.size(); ++c) K_aa(a, c) = K(i, active[c]);
      }
      const LineVector mu_a = K_aa.llt().solve(rhs);
      for (std::size_t a = 0; a < active.size(); ++a) mu[active[a]] = mu_a[a];
    }
    solved = true;
    const LineVector rate = v_free + K * mu;
    for (std::size_t i = 0; i < n; ++i) {
      if ((at[i] > 0 && mu[i] > 0) || (at[i] < 0 && mu[i] < 0)) {
        at[i] = 0;  // it would push (pull) against its bound: free it
        solved = false;
      } else if (at[i] == 0 && (rate[i] > hi[i] || rate[i] < lo[i])) {
        at[i] = rate[i] > hi[i] ? 1 : -1;
        solved = false;
      }
    }
  }
  if (!solved) {  // projected Gauss-Seidel from the last iterate (a fallback, see the constant)
    for (int sweep = 0; sweep < kGaussSeidelSweeps; ++sweep) {
      for (std::size_t i = 0; i < n; ++i) {
        const double rate = v_free[i] + K.row(static_cast<Eigen::Index>(i)).dot(mu);
        const double to_lo = mu[i] + (lo[i] - rate) / K(i, i);
        const double to_hi = mu[i] + (hi[i] - rate) / K(i, i);
        mu[i] = std::max(to_lo, std::min(0.0, to_hi));
      }
    }
  }
  return mu;
}

}  // namespace

// One step, as VehicleModel's direct step (engine/VehicleModelBuild.cpp stepDirect): gravity and
// the elastic lines' pull added to the forces, the articulated-body algorithm's velocities, the
// line limits' impulses, then the positions.
void TeamModel::step() {
  Bullet& b = *bullet_;
  btMultiBody& body = *b.body;
  body.clearConstraintForces();
  body.addBaseForce(b.gravity * body.getBaseMass());
  for (int j = 0; j < body.getNumLinks(); ++j)
    body.addLinkForce(j, b.gravity * body.getLinkMass(j));
  for (std::size_t i = 0; i < lineCount(); ++i) {
    const CableParams& line = params_.lines[i].line;
    if (line.stiffness_EA_N <= 0) continue;
    const double d = body.getJointPos(lineEndLink(i)), d_dot = body.getJointVel(lineEndLink(i));
    const double k = line.stiffness_EA_N / line.length_m;
    const double m_share = params_.payload.mass_kg / static_cast<double>(lineCount());
    const double m_reduced =
        cableReducedMass_kg(m_share, params_.vehicles[params_.lines[i].vehicle].mass_kg);
    const double c = 2.0 * line.damping_ratio * std::sqrt(k * m_reduced);
    const double tension =
        d > line.length_m ? std::max(0.0, k * (d - line.length_m) + c * d_dot) : 0.0;
    b.tension_N[i] = tension;
    body.addJointTorque(lineEndLink(i), -tension);
  }
  body.computeAccelerationsArticulatedBodyAlgorithmMultiDof(dt_s_, b.scratch_r, b.scratch_v,
                                                            b.scratch_m, false, false, false);
  body.clearForcesAndTorques();
  solveLineLimits();
  body.processDeltaVeeMultiDof2();
  body.addSplitV();
  body.stepPositionsMultiDof(dt_s_);
  body.substractSplitV();
  kinematics_valid_ = false;
}

// The rows: per line, its distance's rate must end the step within [d_min, L] (an elastic line:
// d_min only). rate_i = v_i + sum_j K_ij mu_j with K_ij the response of line i's rate to a unit
// impulse on line j's coordinate (K is the inverse mass matrix seen by the coordinates: symmetric
// positive definite). Complementarity: mu_i < 0 (a pull) only with rate_i at its upper bound,
// mu_i > 0 only at its lower, else 0. Solved by an active set: the rows at a bound are solved as
// equalities (Cholesky), a row whose impulse has the wrong sign is freed, a free row beyond a bound
// is fixed to it, until nothing changes; exact to round-off. Rows the free motion keeps within
// their bounds with none at a bound leave the step bit for bit unchanged.
void TeamModel::solveLineLimits() {
  Bullet& b = *bullet_;
  btMultiBody& body = *b.body;
  const std::size_t n = lineCount();
  const btScalar* v = body.getVelocityVector();
  const int dofs = 6 + body.getNumDofs();
  std::vector<int>& dof = b.dof;
  std::vector<int>& at = b.at;  // -1 lower bound, +1 upper, 0 free
  std::vector<double>&lo = b.lo, &hi = b.hi;
  dof.resize(n);
  at.resize(n);
  lo.resize(n);
  hi.resize(n);
  bool any = false;
  for (std::size_t i = 0; i < n; ++i) {
    const CableParams& line = params_.lines[i].line;
    const double q = body.getJointPos(lineEndLink(i));
    dof[i] = 6 + body.getLink(lineEndLink(i)).m_dofOffset;
    lo[i] = (kMinDistanceFraction * line.length_m - q) / dt_s_;
    hi[i] = line.stiffness_EA_N > 0 ? std::numeric_limits<double>::infinity()
                                    : (line.length_m - q) / dt_s_;
    at[i] = v[dof[i]] > hi[i] ? 1 : v[dof[i]] < lo[i] ? -1 : 0;
    any = any || at[i] != 0;
    if (line.stiffness_EA_N <= 0) b.tension_N[i] = 0.0;
  }
  if (!any) return;
  b.unit.assign(static_cast<std::size_t>(dofs), 0.0);
  b.response.resize(n * static_cast<std::size_t>(dofs));
  for (std::size_t j = 0; j < n; ++j) {
    b.unit[static_cast<std::size_t>(dof[j])] = 1.0;
    body.calcAccelerationDeltasMultiDof(b.unit.data(), &b.response[j * dofs], b.scratch_r,
                                        b.scratch_v);
    b.unit[static_cast<std::size_t>(dof[j])] = 0.0;
  }
  LineMatrix K(n, n);
  LineVector v_free(n);
  for (std::size_t i = 0; i < n; ++i) {
    v_free[i] = v[dof[i]];
    for (std::size_t j = 0; j < n; ++j) K(i, j) = b.response[j * dofs + dof[i]];
  }
  const LineVector mu = solveActiveSet(K, v_free, lo, hi, at, b.active);
  for (std::size_t i = 0; i < n; ++i) {
    if (mu[i] != 0.0) body.applyDeltaVeeMultiDof2(&b.response[i * dofs], mu[i]);
    if (mu[i] < 0.0) b.tension_N[i] = -mu[i] / dt_s_;
  }
}

}  // namespace slungsim
