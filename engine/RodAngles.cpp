#include "engine/RodAngles.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace slungsim {
namespace {

// Below this a direction or a derivative is treated as undefined (unit vectors, rad/rad).
constexpr double kDegenerate = 1e-9;

[[noreturn]] void reject(const std::string& what) {
  throw std::invalid_argument(what);
}

std::string attitudeText(const InitialState& s) {
  std::ostringstream out;
  out << "initial.roll_rad = " << s.roll_rad << ", initial.pitch_rad = " << s.pitch_rad
      << ", initial.yaw_rad = " << s.yaw_rad;
  return out.str();
}

void checkAngles(const InitialState& s) {
  auto angle = [](double v, const char* name) {
    if (!(std::abs(v) < M_PI / 2)) {
      std::ostringstream out;
      out << name << " must be in (-pi/2, pi/2), got " << v;
      reject(out.str());
    }
  };
  auto rate = [](double v, const char* name) {
    if (!std::isfinite(v)) reject(std::string(name) + " must be finite, got " + std::to_string(v));
  };
  angle(s.alpha_rad, "initial.alpha_rad");
  angle(s.beta_rad, "initial.beta_rad");
  rate(s.alpha_rate_rad_s, "initial.alpha_rate_rad_s");
  rate(s.beta_rate_rad_s, "initial.beta_rate_rad_s");
}

void checkRequest(const InitialState& s, const PayloadParams& payload) {
  checkAngles(s);
  if (!payload.beta_enabled && (s.beta_rad != 0.0 || s.beta_rate_rad_s != 0.0)) {
    std::ostringstream out;
    out << "initial.beta_rad = " << s.beta_rad
        << " and initial.beta_rate_rad_s = " << s.beta_rate_rad_s
        << " need the beta joint: set payload.beta_enabled: true, or both to 0 (without it the "
           "rod swings in the body x-z plane and beta follows from the attitude)";
    reject(out.str());
  }
}

void checkLimit(double q_rad, const PayloadParams& payload, const InitialState& s) {
  if (!payload.alpha_limit_enabled || std::abs(q_rad) <= payload.alpha_limit_rad) return;
  std::ostringstream out;
  out << "initial.alpha_rad = " << s.alpha_rad << ", initial.beta_rad = " << s.beta_rad << " at "
      << attitudeText(s) << " needs a hinge angle of " << q_rad
      << " rad, beyond the mechanical stop payload.alpha_limit.angle_rad = "
      << payload.alpha_limit_rad;
  reject(out.str());
}

/// One hinge (about y_B): the rod direction in the body x-z plane whose world alpha is alpha0.
HingeState solveAlphaOnly(const InitialState& s, const Eigen::Matrix3d& R_WB,
                          const Eigen::Vector3d& w_W) {
  const Eigen::Vector3d r1 = R_WB.col(0), r2 = R_WB.col(1), r3 = R_WB.col(2);
  // d(q) = R_WB (-sin q, 0, -cos q). alpha(d) = alpha0 <=> d.n = 0 and d.m > 0, with m the
  // requested direction in world x-z and n its normal there.
  const Eigen::Vector3d m(std::sin(s.alpha_rad), 0.0, -std::cos(s.alpha_rad));
  const Eigen::Vector3d n(std::cos(s.alpha_rad), 0.0, std::sin(s.alpha_rad));
  const double a = r1.dot(n), b = r3.dot(n);
  double q = 0.0;
  if (std::hypot(a, b) < kDegenerate) {
    q = std::atan2(-r1.dot(m), -r3.dot(m));  // every q has this alpha: the one closest to m
  } else {
    q = std::atan2(-b, a);  // -a sin q - b cos q = 0; the other root is q + pi
    if (-std::sin(q) * r1.dot(m) - std::cos(q) * r3.dot(m) < 0) q += q > 0 ? -M_PI : M_PI;
  }
  const Eigen::Vector3d d = -std::sin(q) * r1 - std::cos(q) * r3;
  if (!(d.dot(m) > kDegenerate)) {
    std::ostringstream out;
    out << "initial.alpha_rad = " << s.alpha_rad << " cannot be realised at " << attitudeText(s)
        << " with payload.beta_enabled false: the rod swings in the body x-z plane, which holds "
           "no direction with that world-frame alpha";
    reject(out.str());
  }
  // alpha_dot = g . d_dot with d_dot = (w_W + r2 qd) x d; solve for the hinge rate qd.
  const double nxz = d.x() * d.x() + d.z() * d.z();
  const Eigen::Vector3d g(-d.z() / nxz, 0.0, d.x() / nxz);
  const double free_rate = g.dot(w_W.cross(d));
  const double per_qd = g.dot(r2.cross(d));
  HingeState h;
  h.alpha_q_rad = q;
  if (std::abs(per_qd) > kDegenerate) {
    h.alpha_qd_rad_s = (s.alpha_rate_rad_s - free_rate) / per_qd;
  } else if (std::abs(s.alpha_rate_rad_s - free_rate) > 1e-12 * (1.0 + std::abs(free_rate))) {
    std::ostringstream out;
    out << "initial.alpha_rate_rad_s = " << s.alpha_rate_rad_s << " cannot be realised at "
        << attitudeText(s) << " with payload.beta_enabled false: the hinge does not change "
        << "alpha there (alpha_dot is " << free_rate << " from the body rate alone)";
    reject(out.str());
  }
  return h;
}

/// d = u / |u|, u = (tan alpha, tan beta, -1), and d_dot from the requested rates.
LineDirection lineDirection(const InitialState& s) {
  const Eigen::Vector3d u(std::tan(s.alpha_rad), std::tan(s.beta_rad), -1.0);
  LineDirection line;
  line.d_W = u.normalized();
  const Eigen::Vector3d& d = line.d_W;
  const Eigen::Vector3d u_dot(s.alpha_rate_rad_s / (std::cos(s.alpha_rad) * std::cos(s.alpha_rad)),
                              s.beta_rate_rad_s / (std::cos(s.beta_rad) * std::cos(s.beta_rad)),
                              0.0);
  line.d_dot_W = (u_dot - d * d.dot(u_dot)) / u.norm();
  return line;
}

/// Two hinges: any direction off the body y axis, any rates.
HingeState solveAlphaBeta(const InitialState& s, const Eigen::Matrix3d& R_WB,
                          const Eigen::Vector3d& w_W) {
  const LineDirection line = lineDirection(s);
  const Eigen::Vector3d& d = line.d_W;
  const Eigen::Vector3d d_B = R_WB.transpose() * d;
  // d_B = (-sin qa cos qb, sin qb, -cos qa cos qb), cos qb >= 0.
  const double xz = std::hypot(d_B.x(), d_B.z());
  if (xz < kDegenerate) {
    reject("initial.alpha_rad = " + std::to_string(s.alpha_rad) +
           " and initial.beta_rad = " + std::to_string(s.beta_rad) + " put the rod along the " +
           "body y axis at " + attitudeText(s) + " (gimbal lock): the hinge angle is undefined");
  }
  HingeState h;
  h.alpha_q_rad = std::atan2(-d_B.x(), -d_B.z());
  h.beta_q_rad = std::atan2(d_B.y(), xz);
  // The two hinge rates from d_dot: exact, since both sides lie in the plane normal to d and
  // the two joint axes span it off gimbal lock.
  const Eigen::Vector3d& d_dot = line.d_dot_W;
  const Eigen::Vector3d axis_a_W = R_WB.col(1);
  const Eigen::Vector3d axis_b_W =
      R_WB * Eigen::AngleAxisd(h.alpha_q_rad, Eigen::Vector3d::UnitY()) * Eigen::Vector3d::UnitX();
  Eigen::Matrix<double, 3, 2> J;
  J.col(0) = axis_a_W.cross(d);
  J.col(1) = axis_b_W.cross(d);
  const Eigen::Vector2d qd = J.colPivHouseholderQr().solve(d_dot - w_W.cross(d));
  h.alpha_qd_rad_s = qd[0];
  h.beta_qd_rad_s = qd[1];
  return h;
}

}  // namespace

RodAngles rodAnglesOf(const Eigen::Vector3d& d, const Eigen::Vector3d& d_dot) {
  RodAngles r;
  r.alpha_rad = std::atan2(d.x(), -d.z());
  r.beta_rad = std::atan2(d.y(), -d.z());
  const double nxz = d.x() * d.x() + d.z() * d.z();
  const double nyz = d.y() * d.y() + d.z() * d.z();
  r.alpha_rate_rad_s = nxz > 0 ? (-d_dot.x() * d.z() + d.x() * d_dot.z()) / nxz : 0.0;
  r.beta_rate_rad_s = nyz > 0 ? (-d_dot.y() * d.z() + d.y() * d_dot.z()) / nyz : 0.0;
  return r;
}

LineDirection initialLineDirection(const InitialState& initial) {
  checkAngles(initial);
  return lineDirection(initial);
}

HingeState hingeStateFor(const InitialState& s, const PayloadParams& payload,
                         const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& w_W) {
  checkRequest(s, payload);
  const HingeState h =
      payload.beta_enabled ? solveAlphaBeta(s, R_WB, w_W) : solveAlphaOnly(s, R_WB, w_W);
  checkLimit(h.alpha_q_rad, payload, s);
  checkLimit(h.beta_q_rad, payload, s);
  return h;
}

}  // namespace slungsim
