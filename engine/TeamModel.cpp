// The team's multibody (engine/TeamModel.hpp): built from the parameters, stepped directly, its
// lines' limits solved together. With engine/VehicleModel*.cpp the only files that see Bullet.
#include "engine/TeamModel.hpp"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <btBulletDynamicsCommon.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace slungsim {

namespace {

btVector3 toBt(const Eigen::Vector3d& v) {
  return btVector3(v.x(), v.y(), v.z());
}
Eigen::Vector3d toEigen(const btVector3& v) {
  return {v.x(), v.y(), v.z()};
}
Eigen::Matrix3d rotationOf(const btScalar* xyzw) {
  return Eigen::Quaterniond(xyzw[3], xyzw[0], xyzw[1], xyzw[2]).toRotationMatrix();
}
int directionLink(std::size_t line) {
  return 3 * static_cast<int>(line);
}
int lineEndLink(std::size_t line) {
  return 3 * static_cast<int>(line) + 1;
}
int vehicleLink(std::size_t line) {
  return 3 * static_cast<int>(line) + 2;
}

constexpr int kMaxActiveSetIterations = 64;
// The lines' problem is small: matrices of at most kMaxLines rows live on the stack.
using LineMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, TeamModel::kMaxLines,
                                 TeamModel::kMaxLines>;
using LineVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, TeamModel::kMaxLines, 1>;
constexpr int kGaussSeidelSweeps = 10000;  // the fallback only (never needed so far)
constexpr double kTautTolerance = 1e-9;    // relative to the length

}  // namespace

std::string_view payloadShapeName(PayloadShape shape) {
  switch (shape) {
    case PayloadShape::Box:
      return "box";
    case PayloadShape::TriangularPlate:
      return "triangular_plate";
    case PayloadShape::Sphere:
      return "sphere";
  }
  return "box";
}

struct TeamModel::Bullet {
  std::unique_ptr<btMultiBody> body;
  btAlignedObjectArray<btScalar> scratch_r;
  btAlignedObjectArray<btVector3> scratch_v;
  btAlignedObjectArray<btMatrix3x3> scratch_m;
  btVector3 gravity;
  std::vector<double> tension_N;  ///< per line, over the last step
  // the line limits' scratch: per row, the unit impulse's response of every velocity, and the
  // rows' coordinates, bounds and states (sized once: no allocation per step)
  std::vector<btScalar> unit, response;
  std::vector<int> dof, at;
  std::vector<double> lo, hi;
  std::vector<std::size_t> active;
};

TeamModel::TeamModel(const TeamBodyParams& params, double gravity_m_s2, double dt_s)
    : params_(params), gravity_m_s2_(gravity_m_s2), dt_s_(dt_s) {
  const std::size_t n = params.vehicles.size();
  if (n == 0 || n > static_cast<std::size_t>(kMaxLines)) {
    throw std::invalid_argument("a team has 1 to " + std::to_string(kMaxLines) + " vehicles, not " +
                                std::to_string(n));
  }
  if (params.lines.size() != n) {
    throw std::invalid_argument("a team needs one line per vehicle: " + std::to_string(n) +
                                " vehicles, " + std::to_string(params.lines.size()) + " lines");
  }
  line_of_vehicle_.assign(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    const TeamLine& line = params.lines[i];
    if (line.vehicle >= n) {
      throw std::invalid_argument("lines[" + std::to_string(i) + "].vehicle: no vehicle " +
                                  std::to_string(line.vehicle));
    }
    if (line_of_vehicle_[line.vehicle] >= 0) {
      throw std::invalid_argument("lines[" + std::to_string(i) + "].vehicle: vehicle " +
                                  std::to_string(line.vehicle) + " already carries line " +
                                  std::to_string(line_of_vehicle_[line.vehicle]));
    }
    line_of_vehicle_[line.vehicle] = static_cast<int>(i);
    if (!(line.line.length_m > 0) || !std::isfinite(line.line.length_m) ||
        !(line.line.stiffness_EA_N >= 0) || !(line.line.damping_ratio >= 0) ||
        !line.point_P_m.allFinite() || !line.point_B_m.allFinite()) {
      throw std::invalid_argument("lines[" + std::to_string(i) +
                                  "]: length_m must be > 0, stiffness and damping >= 0, "
                                  "points finite");
    }
  }
  for (const VehicleParams& v : params.vehicles) {
    if (!(v.mass_kg > 0) || !((v.inertia_B_kgm2.array() > 0).all())) {
      throw std::invalid_argument("a team's vehicle needs mass_kg > 0 and inertia > 0");
    }
    rotors_.push_back(rotorGeometry(v.rotors));
  }
  const RigidPayloadParams& p = params.payload;
  if (!(p.mass_kg > 0) || !((p.inertia_P_kgm2.array() > 0).all())) {
    throw std::invalid_argument("payload: mass_kg and every inertia must be > 0");
  }
  if (!(dt_s > 0)) throw std::invalid_argument("physics period must be > 0");

  bullet_ = std::make_unique<Bullet>();
  Bullet& b = *bullet_;
  b.gravity = btVector3(0, 0, -gravity_m_s2);
  b.tension_N.assign(n, 0.0);
  b.body = std::make_unique<btMultiBody>(static_cast<int>(3 * n), p.mass_kg, toBt(p.inertia_P_kgm2),
                                         false, false);
  const btQuaternion none = btQuaternion::getIdentity();
  const btVector3 tiny(kLinkInertia_kgm2, kLinkInertia_kgm2, kLinkInertia_kgm2);
  for (std::size_t i = 0; i < n; ++i) {
    const TeamLine& line = params.lines[i];
    const VehicleParams& v = params.vehicles[line.vehicle];
    b.body->setupSpherical(directionLink(i), 0.0, tiny, -1, none, toBt(line.point_P_m),
                           btVector3(0, 0, 0), true);
    b.body->setupPrismatic(lineEndLink(i), kLinkMass_kg, tiny, directionLink(i), none,
                           btVector3(0, 0, 1), btVector3(0, 0, 0), btVector3(0, 0, 0), true);
    b.body->setupSpherical(vehicleLink(i), v.mass_kg, toBt(v.inertia_B_kgm2), lineEndLink(i), none,
                           btVector3(0, 0, 0), toBt(-line.point_B_m), true);
  }
  b.body->finalizeMultiDof();
  b.body->setLinearDamping(0.0);
  b.body->setAngularDamping(0.0);
  b.body->setCanSleep(false);
  b.body->setMaxCoordinateVelocity(1e6);
  b.body->setUseGyroTerm(true);
  b.body->setHasSelfCollision(false);
  setInitialState(TeamInitialState{});
}

TeamModel::~TeamModel() = default;

void TeamModel::setInitialState(const TeamInitialState& s) {
  const std::size_t n = lineCount();
  if (!s.payload_p_W.allFinite() || !s.payload_q_WP.coeffs().allFinite() ||
      !s.payload_v_W.allFinite() || !s.payload_w_W.allFinite()) {
    throw std::invalid_argument("team initial state: the payload's pose and rates must be finite");
  }
  if ((!s.line_dir_W.empty() && s.line_dir_W.size() != n) ||
      (!s.line_distance_m.empty() && s.line_distance_m.size() != n) ||
      (!s.vehicle_q_WB.empty() && s.vehicle_q_WB.size() != vehicleCount())) {
    throw std::invalid_argument(
        "team initial state: one direction and distance per line, one "
        "attitude per vehicle (or none)");
  }
  btMultiBody& body = *bullet_->body;
  const Eigen::Quaterniond q_WP = s.payload_q_WP.normalized();
  const Eigen::Matrix3d R_WP = q_WP.toRotationMatrix();
  const Eigen::Quaterniond q_PW = q_WP.conjugate();
  body.setBasePos(toBt(s.payload_p_W));
  body.setWorldToBaseRot(btQuaternion(q_PW.x(), q_PW.y(), q_PW.z(), q_PW.w()));
  body.setBaseVel(toBt(s.payload_v_W));
  body.setBaseOmega(toBt(s.payload_w_W));
  const btScalar still[3] = {0, 0, 0};
  for (std::size_t i = 0; i < n; ++i) {
    const TeamLine& line = params_.lines[i];
    const Eigen::Vector3d down = s.line_dir_W.empty() ? Eigen::Vector3d(0, 0, -1) : s.line_dir_W[i];
    if (!down.allFinite() || std::abs(down.norm() - 1.0) > 1e-9) {
      throw std::invalid_argument("team initial state: line_dir_W[" + std::to_string(i) +
                                  "] must be a unit vector");
    }
    const double L = line.line.length_m;
    const double d =
        s.line_distance_m.empty() || s.line_distance_m[i] == 0 ? L : s.line_distance_m[i];
    if (!(d <= L) || !(d >= kMinDistanceFraction * L)) {
      throw std::invalid_argument("team initial state: line_distance_m[" + std::to_string(i) +
                                  "] must be in [" + std::to_string(kMinDistanceFraction * L) +
                                  ", " + std::to_string(L) + "]");
    }
    // The direction link's z axis points up the line: q_PG turns payload z onto it.
    const Eigen::Quaterniond q_PG =
        Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), R_WP.transpose() * -down)
            .normalized();
    const Eigen::Quaterniond q_WG = q_WP * q_PG;
    const Eigen::Quaterniond q_WB = s.vehicle_q_WB.empty()
                                        ? Eigen::Quaterniond::Identity()
                                        : s.vehicle_q_WB[line.vehicle].normalized();
    if (!q_WB.coeffs().allFinite()) {
      throw std::invalid_argument("team initial state: vehicle attitudes must be finite");
    }
    const Eigen::Quaterniond q_GB = (q_WG.conjugate() * q_WB).normalized();
    const btScalar qg[4] = {q_PG.x(), q_PG.y(), q_PG.z(), q_PG.w()};
    const btScalar qb[4] = {q_GB.x(), q_GB.y(), q_GB.z(), q_GB.w()};
    body.setJointPosMultiDof(directionLink(i), qg);
    body.setJointVelMultiDof(directionLink(i), still);
    body.setJointPos(lineEndLink(i), d);
    body.setJointVel(lineEndLink(i), 0.0);
    body.setJointPosMultiDof(vehicleLink(i), qb);
    body.setJointVelMultiDof(vehicleLink(i), still);
  }
  body.clearForcesAndTorques();
  std::fill(bullet_->tension_N.begin(), bullet_->tension_N.end(), 0.0);
  kinematics_valid_ = false;
}

MultibodyState TeamModel::state() const {
  const btMultiBody& body = *bullet_->body;
  MultibodyState s;
  s.base_position_W_m = toEigen(body.getBasePos());
  const btQuaternion& q = body.getWorldToBaseRot();
  s.base_rotation_BW_xyzw = Eigen::Vector4d(q.x(), q.y(), q.z(), q.w());
  s.base_velocity_W_m_s = toEigen(body.getBaseVel());
  s.base_angular_velocity_W_rad_s = toEigen(body.getBaseOmega());
  for (int i = 0; i < body.getNumLinks(); ++i) {
    const btScalar* pos = body.getJointPosMultiDof(i);
    const btScalar* vel = body.getJointVelMultiDof(i);
    s.joint_positions.insert(s.joint_positions.end(), pos, pos + body.getLink(i).m_posVarCount);
    s.joint_velocities.insert(s.joint_velocities.end(), vel, vel + body.getLink(i).m_dofCount);
  }
  s.line_tensions_N = bullet_->tension_N;
  return s;
}

void TeamModel::setState(const MultibodyState& s) {
  btMultiBody& body = *bullet_->body;
  if (s.joint_positions.size() != static_cast<std::size_t>(body.getNumPosVars()) ||
      s.joint_velocities.size() != static_cast<std::size_t>(body.getNumDofs()) ||
      s.line_tensions_N.size() != lineCount()) {
    throw std::invalid_argument(
        "state has " + std::to_string(s.joint_positions.size()) + " joint positions and " +
        std::to_string(s.joint_velocities.size()) + " joint velocities; this team has " +
        std::to_string(body.getNumPosVars()) + " and " + std::to_string(body.getNumDofs()));
  }
  const Eigen::Vector4d& q = s.base_rotation_BW_xyzw;
  body.setBasePos(toBt(s.base_position_W_m));
  body.setWorldToBaseRot(btQuaternion(q[0], q[1], q[2], q[3]));
  body.setBaseVel(toBt(s.base_velocity_W_m_s));
  body.setBaseOmega(toBt(s.base_angular_velocity_W_rad_s));
  std::size_t next_q = 0, next_qd = 0;
  for (int i = 0; i < body.getNumLinks(); ++i) {
    body.setJointPosMultiDof(i, s.joint_positions.data() + next_q);
    body.setJointVelMultiDof(i, s.joint_velocities.data() + next_qd);
    next_q += static_cast<std::size_t>(body.getLink(i).m_posVarCount);
    next_qd += static_cast<std::size_t>(body.getLink(i).m_dofCount);
  }
  bullet_->tension_N = s.line_tensions_N;
  body.clearForcesAndTorques();
  kinematics_valid_ = false;
}

void TeamModel::applyRotorForces(std::size_t vehicle, const RotorValues& f) {
  const Eigen::Matrix3d& R_WB = kinematics().vehicles[vehicle].R_WB;
  const double yaw_moment = params_.vehicles[vehicle].rotors.yaw_moment_per_thrust_m;
  Eigen::Vector3d force_W = Eigen::Vector3d::Zero(), torque_W = Eigen::Vector3d::Zero();
  for (int i = 0; i < kRotorCount; ++i) {
    const RotorGeometry& r = rotors_[vehicle][i];
    const Eigen::Vector3d axis_W = R_WB * r.thrust_axis_B;
    const Eigen::Vector3d f_W = axis_W * f[i];
    force_W += f_W;
    torque_W += (R_WB * r.position_B_m).cross(f_W);
    torque_W -= axis_W * (r.spin * yaw_moment * f[i]);  // the rotor's reaction (VehicleModel)
  }
  const int link = vehicleLink(static_cast<std::size_t>(line_of_vehicle_[vehicle]));
  bullet_->body->addLinkForce(link, toBt(force_W));
  bullet_->body->addLinkTorque(link, toBt(torque_W));
}

void TeamModel::applyForce(int vehicle, const Eigen::Vector3d& force_W,
                           const Eigen::Vector3d& point_W) {
  const TeamKinematics& k = kinematics();
  const TeamKinematics::Body& on = vehicle < 0 ? k.payload : k.vehicles.at(vehicle);
  const Eigen::Vector3d torque_W = (point_W - on.p_W).cross(force_W);
  btMultiBody& body = *bullet_->body;
  if (vehicle < 0) {
    body.addBaseForce(toBt(force_W));
    body.addBaseTorque(toBt(torque_W));
  } else {
    const int link = vehicleLink(static_cast<std::size_t>(line_of_vehicle_[vehicle]));
    body.addLinkForce(link, toBt(force_W));
    body.addLinkTorque(link, toBt(torque_W));
  }
}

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
  LineVector mu = LineVector::Zero(n);
  bool solved = false;
  std::vector<std::size_t>& active = b.active;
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
  for (std::size_t i = 0; i < n; ++i) {
    if (mu[i] != 0.0) body.applyDeltaVeeMultiDof2(&b.response[i * dofs], mu[i]);
    if (mu[i] < 0.0) b.tension_N[i] = -mu[i] / dt_s_;
  }
}

const TeamKinematics& TeamModel::kinematics() const {
  if (!kinematics_valid_) {
    computeKinematics();
    kinematics_valid_ = true;
  }
  return kinematics_;
}

// From the coordinates: the payload (the base), then down each branch (engine/TeamModel.hpp).
// A spherical joint's position is the child's rotation in its parent's frame (x, y, z, w), its
// rate the relative angular velocity in the child's frame; the prismatic coordinate is the
// distance along the direction link's z axis.
void TeamModel::computeKinematics() const {
  const btMultiBody& body = *bullet_->body;
  TeamKinematics& k = kinematics_;
  k.vehicles.resize(vehicleCount());
  k.lines.resize(lineCount());
  const btQuaternion& q_PW = body.getWorldToBaseRot();
  k.payload.p_W = toEigen(body.getBasePos());
  k.payload.v_W = toEigen(body.getBaseVel());
  k.payload.w_W = toEigen(body.getBaseOmega());
  k.payload.R_WB =
      Eigen::Quaterniond(q_PW.w(), q_PW.x(), q_PW.y(), q_PW.z()).conjugate().toRotationMatrix();
  for (std::size_t i = 0; i < lineCount(); ++i) {
    const TeamLine& line = params_.lines[i];
    TeamKinematics::Line& l = k.lines[i];
    TeamKinematics::Body& v = k.vehicles[line.vehicle];
    const Eigen::Vector3d r_PA = k.payload.R_WB * line.point_P_m;
    l.p_bottom_W = k.payload.p_W + r_PA;
    l.v_bottom_W = k.payload.v_W + k.payload.w_W.cross(r_PA);
    const Eigen::Matrix3d R_WG =
        k.payload.R_WB * rotationOf(body.getJointPosMultiDof(directionLink(i)));
    const btScalar* wg = body.getJointVelMultiDof(directionLink(i));
    const Eigen::Vector3d w_G = k.payload.w_W + R_WG * Eigen::Vector3d(wg[0], wg[1], wg[2]);
    const Eigen::Vector3d up = R_WG.col(2);
    const double d = body.getJointPos(lineEndLink(i)), d_dot = body.getJointVel(lineEndLink(i));
    l.p_top_W = l.p_bottom_W + d * up;
    l.v_top_W = l.v_bottom_W + w_G.cross(d * up) + d_dot * up;
    l.dir_W = -up;
    l.dir_rate_W = -w_G.cross(up);
    l.length_m = d;
    l.length_rate_m_s = d_dot;
    v.R_WB = R_WG * rotationOf(body.getJointPosMultiDof(vehicleLink(i)));
    const btScalar* wb = body.getJointVelMultiDof(vehicleLink(i));
    v.w_W = w_G + v.R_WB * Eigen::Vector3d(wb[0], wb[1], wb[2]);
    const Eigen::Vector3d r_AV = v.R_WB * -line.point_B_m;
    v.p_W = l.p_top_W + r_AV;
    v.v_W = l.v_top_W + v.w_W.cross(r_AV);
  }
}

const std::vector<double>& TeamModel::lineTensions_N() const {
  return bullet_->tension_N;
}

bool TeamModel::lineTaut(std::size_t line) const {
  const double L = params_.lines[line].line.length_m;
  return bullet_->tension_N[line] > 0 ||
         bullet_->body->getJointPos(lineEndLink(line)) >= L * (1.0 - kTautTolerance);
}

bool TeamModel::finite() const {
  const btMultiBody& body = *bullet_->body;
  const btQuaternion& q = body.getWorldToBaseRot();
  double sum = q.x() + q.y() + q.z() + q.w() + body.getBasePos().x() + body.getBasePos().y() +
               body.getBasePos().z();
  const btScalar* rates = body.getVelocityVector();
  for (int i = 0; i < 6 + body.getNumDofs(); ++i) sum += rates[i];
  for (int link = 0; link < body.getNumLinks(); ++link) {
    const btScalar* q_link = body.getJointPosMultiDof(link);
    for (int j = 0; j < body.getLink(link).m_posVarCount; ++j) sum += q_link[j];
  }
  return std::isfinite(sum);
}

std::vector<TeamModel::BodyState> TeamModel::bodyStates() const {
  const TeamKinematics& k = kinematics();
  std::vector<BodyState> bodies;
  bodies.push_back({k.payload, params_.payload.mass_kg, params_.payload.inertia_P_kgm2});
  const Eigen::Vector3d tiny = Eigen::Vector3d::Constant(kLinkInertia_kgm2);
  const btMultiBody& body = *bullet_->body;
  for (std::size_t i = 0; i < lineCount(); ++i) {
    const TeamKinematics::Line& l = k.lines[i];
    const Eigen::Matrix3d R_WG =
        k.payload.R_WB * rotationOf(body.getJointPosMultiDof(directionLink(i)));
    const btScalar* wg = body.getJointVelMultiDof(directionLink(i));
    const Eigen::Vector3d w_G = k.payload.w_W + R_WG * Eigen::Vector3d(wg[0], wg[1], wg[2]);
    bodies.push_back({{l.p_bottom_W, l.v_bottom_W, R_WG, w_G}, 0.0, tiny});
    bodies.push_back({{l.p_top_W, l.v_top_W, R_WG, w_G}, kLinkMass_kg, tiny});
    const VehicleParams& vp = params_.vehicles[params_.lines[i].vehicle];
    bodies.push_back({k.vehicles[params_.lines[i].vehicle], vp.mass_kg, vp.inertia_B_kgm2});
  }
  return bodies;
}

Eigen::Vector3d TeamModel::linearMomentum_W() const {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (const BodyState& b : bodyStates()) p += b.mass_kg * b.body.v_W;
  return p;
}

Eigen::Vector3d TeamModel::angularMomentum_W() const {
  Eigen::Vector3d h = Eigen::Vector3d::Zero();
  for (const BodyState& b : bodyStates()) {
    const Eigen::Matrix3d I_W = b.body.R_WB * b.inertia_kgm2.asDiagonal() * b.body.R_WB.transpose();
    h += b.body.p_W.cross(b.mass_kg * b.body.v_W) + I_W * b.body.w_W;
  }
  return h;
}

double TeamModel::mechanicalEnergy_J() const {
  double e = 0.0;
  for (const BodyState& b : bodyStates()) {
    const Eigen::Vector3d w_B = b.body.R_WB.transpose() * b.body.w_W;
    e += 0.5 * b.mass_kg * b.body.v_W.squaredNorm() +
         0.5 * w_B.dot(b.inertia_kgm2.asDiagonal() * w_B) +
         b.mass_kg * gravity_m_s2_ * b.body.p_W.z();
  }
  for (std::size_t i = 0; i < lineCount(); ++i) {
    const CableParams& line = params_.lines[i].line;
    const double stretch = kinematics().lines[i].length_m - line.length_m;
    if (line.stiffness_EA_N > 0 && stretch > 0) {
      e += 0.5 * line.stiffness_EA_N / line.length_m * stretch * stretch;
    }
  }
  return e;
}

double TeamModel::totalMass_kg() const {
  double m = params_.payload.mass_kg + kLinkMass_kg * static_cast<double>(lineCount());
  for (const VehicleParams& v : params_.vehicles) m += v.mass_kg;
  return m;
}

}  // namespace slungsim
