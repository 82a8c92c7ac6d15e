#include "render/CameraFraming.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "render/PayloadShape.hpp"

namespace slungsim {

namespace {

double degToRad(double deg) {
  return deg * std::numbers::pi / 180.0;
}

/// rho / H: the framing circle's radius as a fraction of the image height.
double circleFraction(const FramingLens& lens) {
  return kFrameRadiusFraction * std::min(lens.width_px, lens.height_px) / lens.height_px;
}

/// sin(theta) of the cone the framing circle subtends at the eye (perspective).
double sinCircleHalfAngle(const FramingLens& lens) {
  const double tan_theta = circleFraction(lens) * 2.0 * std::tan(0.5 * degToRad(lens.fov_deg));
  return tan_theta / std::sqrt(1.0 + tan_theta * tan_theta);
}

}  // namespace

double vehicleRadius_m(const SceneInfo& scene) {
  return kVehicleRadiusArms * scene.arm_length_m;
}

void appendFramedBodies(const SimSample& s, const SceneInfo& scene, double mass_radius_m,
                        std::vector<Ball>& out) {
  const double r_v = vehicleRadius_m(scene);
  for (const VehicleKinematics& v : s.body.vehicles) {
    if (v.p_W.allFinite()) out.push_back({v.p_W, r_v});
  }
  for (const Eigen::Vector3d& p : payloadPolyline(s, scene)) {
    if (p.allFinite()) out.push_back({p, 0.0});
  }
  if (s.body.p_mass_W.allFinite()) out.push_back({s.body.p_mass_W, mass_radius_m});
}

Ball boundingSphere(std::span<const Ball> balls) {
  if (balls.empty()) return {};
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  for (const Ball& b : balls) {
    lo = lo.cwiseMin(b.centre_W - Eigen::Vector3d::Constant(b.radius_m));
    hi = hi.cwiseMax(b.centre_W + Eigen::Vector3d::Constant(b.radius_m));
  }
  Ball out{0.5 * (lo + hi), 0.0};
  for (const Ball& b : balls) {
    out.radius_m = std::max(out.radius_m, (b.centre_W - out.centre_W).norm() + b.radius_m);
  }
  return out;
}

Ball mergeSpheres(const Ball& a, const Ball& b) {
  const Eigen::Vector3d d = b.centre_W - a.centre_W;
  const double dist = d.norm();
  if (dist + b.radius_m <= a.radius_m) return a;
  if (dist + a.radius_m <= b.radius_m) return b;
  const double r = 0.5 * (dist + a.radius_m + b.radius_m);
  // dist > 0 here: equal centres would have returned above.
  return {a.centre_W + (r - a.radius_m) / dist * d, r};
}

double maxFramedRadius_m(double vehicle_radius_m, const FramingLens& lens) {
  const double m = kMinVehicleFraction;
  if (lens.orthographic) return 2.0 * vehicle_radius_m / m * circleFraction(lens);
  const double f_px = lens.height_px / (2.0 * std::tan(0.5 * degToRad(lens.fov_deg)));
  const double depth_per_radius = 1.0 / sinCircleHalfAngle(lens) + 1.0;  // (D + r) / r
  return 2.0 * vehicle_radius_m * f_px / (m * lens.height_px * depth_per_radius);
}

Ball smoothSphere(const Ball& previous, const Ball& target, double dt_s, double tau_s) {
  const double dt = std::max(dt_s, 0.0);
  const double a_c = 1.0 - std::exp(-dt / tau_s);
  const double tau_r = target.radius_m > previous.radius_m ? 0.5 * tau_s : 3.0 * tau_s;
  const double a_r = 1.0 - std::exp(-dt / tau_r);
  return {previous.centre_W + a_c * (target.centre_W - previous.centre_W),
          previous.radius_m + a_r * (target.radius_m - previous.radius_m)};
}

Ball constrainSphere(const Ball& target, const Ball& must, double min_radius_m,
                     double max_radius_m) {
  const double lo = std::min(min_radius_m, max_radius_m);
  Ball out{target.centre_W, std::clamp(target.radius_m, lo, max_radius_m)};
  if (must.radius_m >= out.radius_m && must.radius_m >= max_radius_m) {
    return {must.centre_W, std::max(must.radius_m, out.radius_m)};  // only this frame fits
  }
  const Eigen::Vector3d d = must.centre_W - out.centre_W;
  const double need = d.norm() + must.radius_m;
  if (need <= out.radius_m) return out;
  out.radius_m = std::min(std::max(out.radius_m, need), max_radius_m);  // zoom out first ...
  const double shift = need - out.radius_m;                             // ... then pan
  if (shift > 0.0) out.centre_W += shift / d.norm() * d;
  return out;
}

CameraPose poseForSphere(const Ball& sphere, const Eigen::Vector3d& from_W,
                         const FramingLens& lens) {
  CameraPose pose;
  pose.target_W = sphere.centre_W;
  pose.fov_deg = lens.fov_deg;
  if (lens.orthographic) {
    pose.ortho_height_m = std::max(lens.min_ortho_height_m, sphere.radius_m / circleFraction(lens));
    pose.eye_W = sphere.centre_W + (sphere.radius_m + 2.0) * from_W;
    return pose;
  }
  pose.eye_W = sphere.centre_W + sphere.radius_m / sinCircleHalfAngle(lens) * from_W;
  return pose;
}

}  // namespace slungsim
