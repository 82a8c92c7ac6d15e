// The speculative joint limits (engine/VehicleModelBullet.hpp): the world path's constraint rows
// (the cable's length, the rod's stop with a ground) and the direct path's solve of the rod's
// hinge stops without the world. Both ask the same of each row: the step ends within the limit.
#include <algorithm>
#include <cmath>

#include "engine/VehicleModelBullet.hpp"

namespace slungsim {

using namespace vehicle_bullet;

void SpeculativeJointLimit::createConstraintRows(btMultiBodyConstraintArray& rows,
                                                 btMultiBodyJacobianData& data,
                                                 const btContactSolverInfo& info) {
  if (m_numDofsFinalized != m_jacSizeBoth) finalizeMultiDof();
  const btScalar q = m_bodyA->getJointPos(m_linkA);
  setPosition(0, q - m_lowerBound);
  setPosition(1, m_upperBound - q);
  const btMultibodyLink& link = m_bodyA->getLink(m_linkA);
  const btVector3 zero(0, 0, 0);
  for (int row = 0; row < getNumRows(); ++row) {
    btMultiBodySolverConstraint& c = rows.expandNonInitializing();
    c.m_orgConstraint = this;
    c.m_orgDofIndex = row;
    c.m_multiBodyA = m_bodyA;
    c.m_multiBodyB = m_bodyB;
    const btScalar rel_vel =
        fillMultiBodyConstraint(c, data, jacobianA(row), jacobianB(row), zero, zero, zero, zero, 0,
                                info, 0, m_maxAppliedImpulse);
    // The directions only matter to rigid bodies (none here); set as Bullet's limit sets them.
    const double sign = row ? -1.0 : 1.0;
    const btQuaternion& rotation = link.m_cachedWorldTransform.getRotation();
    if (link.m_jointType == btMultibodyLink::eRevolute) {
      const btVector3 axis = sign * quatRotate(rotation, link.m_axes[0].m_topVec);
      c.m_contactNormal1.setZero();
      c.m_contactNormal2.setZero();
      c.m_relpos1CrossNormal = axis;
      c.m_relpos2CrossNormal = -axis;
    } else {
      const btVector3 axis = sign * quatRotate(rotation, link.m_axes[0].m_bottomVec);
      c.m_contactNormal1 = axis;
      c.m_contactNormal2 = -axis;
      c.m_relpos1CrossNormal.setZero();
      c.m_relpos2CrossNormal.setZero();
    }
    // rel_vel is the rate toward the free side; end the step at the limit at the latest.
    c.m_rhs = (-getPosition(row) / info.m_timeStep - rel_vel) * c.m_jacDiagABInv;
    c.m_rhsPenetration = 0;
  }
}

namespace {
constexpr int kStopIterations = 32;         // Gauss-Seidel sweeps; one suffices for one stop
constexpr double kStopConvergence = 1e-15;  // relative change of the impulses that ends them
}  // namespace

// The rows of SpeculativeJointLimit, for the stops of one body, solved as the world's solver
// would but exactly: the joint rate after this step's forces must end the step within
// [lower, upper], i.e. lie in [(lower - q) / dt, (upper - q) / dt]. With one stop the answer is
// one division; with two (alpha and beta) the 2x2 problem is solved by Gauss-Seidel to round-off.
// Each stop's impulse mu (a joint torque times dt) is a projection onto its complementarity:
// mu > 0 only with the rate at its lower bound, mu < 0 only at its upper bound, else 0. The
// impulses enter through the solver's delta-v buffer, applied by processDeltaVeeMultiDof2 as in
// the world's step; a stop the free motion does not reach leaves the step bit for bit unchanged.
void VehicleModel::Bullet::solveStops(double dt) {
  btMultiBody& bod = *body;
  const btScalar* v = bod.getVelocityVector();
  const int n = 6 + bod.getNumDofs();
  const std::size_t k = stops.size();
  double min_rate[2], max_rate[2], impulse[2] = {0.0, 0.0};
  int dof[2];
  bool reached = false;
  for (std::size_t i = 0; i < k; ++i) {
    const double q = bod.getJointPos(stops[i].link);
    dof[i] = 6 + bod.getLink(stops[i].link).m_dofOffset;
    min_rate[i] = (stops[i].lower_rad - q) / dt;
    max_rate[i] = (stops[i].upper_rad - q) / dt;
    reached = reached || v[dof[i]] < min_rate[i] || v[dof[i]] > max_rate[i];
  }
  if (!reached) return;
  // The response of every velocity to a unit impulse on each stop's joint: M^-1 e_dof.
  stop_unit.assign(static_cast<std::size_t>(n), 0.0);
  stop_response.resize(k * static_cast<std::size_t>(n));
  for (std::size_t i = 0; i < k; ++i) {
    stop_unit[static_cast<std::size_t>(dof[i])] = 1.0;
    bod.calcAccelerationDeltasMultiDof(stop_unit.data(), &stop_response[i * n], scratch_r,
                                       scratch_v);
    stop_unit[static_cast<std::size_t>(dof[i])] = 0.0;
  }
  auto response = [&](std::size_t of, std::size_t to) { return stop_response[to * n + dof[of]]; };
  for (int sweep = 0; sweep < kStopIterations; ++sweep) {
    double change = 0.0, size = 0.0;
    for (std::size_t i = 0; i < k; ++i) {
      double rate = v[dof[i]];
      for (std::size_t j = 0; j < k; ++j) rate += response(i, j) * impulse[j];
      const double a = response(i, i);
      const double to_min = impulse[i] + (min_rate[i] - rate) / a;
      const double to_max = impulse[i] + (max_rate[i] - rate) / a;
      const double next = std::max(to_min, std::min(0.0, to_max));
      change = std::max(change, std::abs(next - impulse[i]));
      size = std::max(size, std::abs(next));
      impulse[i] = next;
    }
    if (k == 1 || change <= kStopConvergence * size) break;
  }
  for (std::size_t i = 0; i < k; ++i) {
    if (impulse[i] != 0.0) bod.applyDeltaVeeMultiDof2(&stop_response[i * n], impulse[i]);
  }
}

}  // namespace slungsim
