// The team's multibody (engine/TeamModel.hpp): built from the parameters, placed, its state read
// and restored, forces applied. The step is in TeamModelStep.cpp, the kinematics and the sums in
// TeamModelKinematics.cpp; the Bullet objects in TeamModelBullet.hpp.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "engine/TeamModelBullet.hpp"

namespace slungsim {

using namespace team_bullet;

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
namespace {

/// Throws std::invalid_argument for a team that cannot be built; returns each vehicle's line.
std::vector<int> checkTeam(const TeamBodyParams& params, double dt_s) {
  const std::size_t n = params.vehicles.size();
  if (n == 0 || n > static_cast<std::size_t>(TeamModel::kMaxLines)) {
    throw std::invalid_argument("a team has 1 to " + std::to_string(TeamModel::kMaxLines) +
                                " vehicles, not " + std::to_string(n));
  }
  if (params.lines.size() != n) {
    throw std::invalid_argument("a team needs one line per vehicle: " + std::to_string(n) +
                                " vehicles, " + std::to_string(params.lines.size()) + " lines");
  }
  std::vector<int> line_of_vehicle(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    const TeamLine& line = params.lines[i];
    if (line.vehicle >= n) {
      throw std::invalid_argument("lines[" + std::to_string(i) + "].vehicle: no vehicle " +
                                  std::to_string(line.vehicle));
    }
    if (line_of_vehicle[line.vehicle] >= 0) {
      throw std::invalid_argument("lines[" + std::to_string(i) + "].vehicle: vehicle " +
                                  std::to_string(line.vehicle) + " already carries line " +
                                  std::to_string(line_of_vehicle[line.vehicle]));
    }
    line_of_vehicle[line.vehicle] = static_cast<int>(i);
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
  }
  const RigidPayloadParams& p = params.payload;
  if (!(p.mass_kg > 0) || !((p.inertia_P_kgm2.array() > 0).all())) {
    throw std::invalid_argument("payload: mass_kg and every inertia must be > 0");
  }
  if (!(dt_s > 0)) throw std::invalid_argument("physics period must be > 0");
  return line_of_vehicle;
}

/// The tree of engine/TeamModel.hpp: the payload as the base, three links per line.
std::unique_ptr<btMultiBody> buildTeamBody(const TeamBodyParams& params) {
  const std::size_t n = params.lines.size();
  const RigidPayloadParams& p = params.payload;
  auto body = std::make_unique<btMultiBody>(static_cast<int>(3 * n), p.mass_kg,
                                            toBt(p.inertia_P_kgm2), false, false);
  const btQuaternion none = btQuaternion::getIdentity();
  const double I = TeamModel::kLinkInertia_kgm2;
  const btVector3 tiny(I, I, I);
  for (std::size_t i = 0; i < n; ++i) {
    const TeamLine& line = params.lines[i];
    const VehicleParams& v = params.vehicles[line.vehicle];
    body->setupSpherical(directionLink(i), 0.0, tiny, -1, none, toBt(line.point_P_m),
                         btVector3(0, 0, 0), true);
    body->setupPrismatic(lineEndLink(i), TeamModel::kLinkMass_kg, tiny, directionLink(i), none,
                         btVector3(0, 0, 1), btVector3(0, 0, 0), btVector3(0, 0, 0), true);
    body->setupSpherical(vehicleLink(i), v.mass_kg, toBt(v.inertia_B_kgm2), lineEndLink(i), none,
                         btVector3(0, 0, 0), toBt(-line.point_B_m), true);
  }
  body->finalizeMultiDof();
  body->setLinearDamping(0.0);  // Bullet's default 0.04 would damp the swing
  body->setAngularDamping(0.0);
  body->setCanSleep(false);
  body->setMaxCoordinateVelocity(1e6);
  body->setUseGyroTerm(true);
  body->setHasSelfCollision(false);
  return body;
}

/// Line i's branch at rest relative to the payload (attitude q_WP): its direction `down` (from the
/// vehicle to the payload), the attachments' distance d, the vehicle's attitude q_WB.
void placeLine(btMultiBody& body, std::size_t i, double length_m, const Eigen::Vector3d& down,
               double d, const Eigen::Quaterniond& q_WP, const Eigen::Quaterniond& q_WB) {
  if (!down.allFinite() || std::abs(down.norm() - 1.0) > 1e-9) {
    throw std::invalid_argument("team initial state: line_dir_W[" + std::to_string(i) +
                                "] must be a unit vector");
  }
  const double d_min = TeamModel::kMinDistanceFraction * length_m;
  if (!(d <= length_m) || !(d >= d_min)) {
    throw std::invalid_argument("team initial state: line_distance_m[" + std::to_string(i) +
                                "] must be in [" + std::to_string(d_min) + ", " +
                                std::to_string(length_m) + "]");
  }
  if (!q_WB.coeffs().allFinite()) {
    throw std::invalid_argument("team initial state: vehicle attitudes must be finite");
  }
  // The direction link's z axis points up the line: q_PG turns payload z onto it.
  const Eigen::Quaterniond q_PG =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(),
                                         q_WP.toRotationMatrix().transpose() * -down)
          .normalized();
  const Eigen::Quaterniond q_GB = ((q_WP * q_PG).conjugate() * q_WB).normalized();
  const btScalar qg[4] = {q_PG.x(), q_PG.y(), q_PG.z(), q_PG.w()};
  const btScalar qb[4] = {q_GB.x(), q_GB.y(), q_GB.z(), q_GB.w()};
  const btScalar still[3] = {0, 0, 0};
  body.setJointPosMultiDof(directionLink(i), qg);
  body.setJointVelMultiDof(directionLink(i), still);
  body.setJointPos(lineEndLink(i), d);
  body.setJointVel(lineEndLink(i), 0.0);
  body.setJointPosMultiDof(vehicleLink(i), qb);
  body.setJointVelMultiDof(vehicleLink(i), still);
}

}  // namespace

TeamModel::TeamModel(const TeamBodyParams& params, double gravity_m_s2, double dt_s)
    : params_(params),
      gravity_m_s2_(gravity_m_s2),
      dt_s_(dt_s),
      line_of_vehicle_(checkTeam(params, dt_s)) {
  for (const VehicleParams& v : params.vehicles) rotors_.push_back(rotorGeometry(v.rotors));
  bullet_ = std::make_unique<Bullet>();
  bullet_->gravity = btVector3(0, 0, -gravity_m_s2);
  bullet_->tension_N.assign(params.lines.size(), 0.0);
  bullet_->body = buildTeamBody(params);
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
  const Eigen::Quaterniond q_PW = q_WP.conjugate();
  body.setBasePos(toBt(s.payload_p_W));
  body.setWorldToBaseRot(btQuaternion(q_PW.x(), q_PW.y(), q_PW.z(), q_PW.w()));
  body.setBaseVel(toBt(s.payload_v_W));
  body.setBaseOmega(toBt(s.payload_w_W));
  for (std::size_t i = 0; i < n; ++i) {
    const TeamLine& line = params_.lines[i];
    const Eigen::Vector3d down = s.line_dir_W.empty() ? Eigen::Vector3d(0, 0, -1) : s.line_dir_W[i];
    const double d = s.line_distance_m.empty() || s.line_distance_m[i] == 0 ? line.line.length_m
                                                                            : s.line_distance_m[i];
    const Eigen::Quaterniond q_WB = s.vehicle_q_WB.empty()
                                        ? Eigen::Quaterniond::Identity()
                                        : s.vehicle_q_WB[line.vehicle].normalized();
    placeLine(body, i, line.line.length_m, down, d, q_WP, q_WB);
  }
  body.clearForcesAndTorques();
  std::fill(bullet_->tension_N.begin(), bullet_->tension_N.end(), 0.0);
  kinematics_valid_ = false;
}

MultibodyState TeamModel::state() const {
  MultibodyState s = multibody::coordinatesOf(*bullet_->body);
  s.line_tensions_N = bullet_->tension_N;
  return s;
}

void TeamModel::setState(const MultibodyState& s) {
  btMultiBody& body = *bullet_->body;
  multibody::checkCoordinateCounts(body, s, "team");
  if (s.line_tensions_N.size() != lineCount()) {
    throw std::invalid_argument("state has " + std::to_string(s.line_tensions_N.size()) +
                                " line tensions; this team has " + std::to_string(lineCount()) +
                                " lines");
  }
  multibody::restoreCoordinates(body, s);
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

}  // namespace slungsim
