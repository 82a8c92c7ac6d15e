#include "render/SceneParts.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "render/PayloadShape.hpp"

namespace slungsim {

namespace {

constexpr double kReferenceArm_m = 0.16;  // the parts' sizes below are drawn for this arm length

Eigen::Matrix4d trs(const Eigen::Vector3d& t, const Eigen::Matrix3d& R, const Eigen::Vector3d& s) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 3>(0, 0) = R * s.asDiagonal();
  m.block<3, 1>(0, 3) = t;
  return m;
}

/// A part along the segment a -> b (the unit primitive's z axis), diameter `diameter`.
Eigen::Matrix4d segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double diameter,
                        bool centred) {
  const Eigen::Vector3d d = b - a;
  const double len = std::max(d.norm(), 1e-6);
  const Eigen::Matrix3d R =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d / len).toRotationMatrix();
  return trs(centred ? Eigen::Vector3d(0.5 * (a + b)) : a, R,
             Eigen::Vector3d(diameter, diameter, len));
}

MeshInstance inst(const Eigen::Matrix4d& m, const Eigen::Vector4f& rgba, float unlit = 0.0f) {
  MeshInstance i;
  i.model_W = m.cast<float>();
  i.rgba = rgba;
  i.unlit = unlit;
  return i;
}

/// The frame (shell, one arm to each rotor hub of the layout) at pose (p, R) with colours scaled
/// by `alpha`.
void addFrame(std::vector<MeshInstance>& boxes, std::vector<MeshInstance>* spheres,
              const Eigen::Vector3d& p, const Eigen::Matrix3d& R, double d,
              const std::array<Eigen::Vector3d, 4>& rotors_B, float alpha) {
  const double sc = d / kReferenceArm_m;
  auto body = [&](const Eigen::Vector3d& t_B, const Eigen::Vector3d& size) {
    return trs(p + R * t_B, R, size);
  };
  const Eigen::Vector4f dark(0.16f, 0.17f, 0.19f, alpha), shell(0.25f, 0.28f, 0.33f, alpha);
  if (spheres)
    spheres->push_back(inst(body({0, 0, 0}, Eigen::Vector3d(0.11, 0.09, 0.05) * sc), shell));
  boxes.push_back(inst(body({0, 0, 0.022 * sc}, Eigen::Vector3d(0.07, 0.05, 0.012) * sc),
                       Eigen::Vector4f(0.95f, 0.45f, 0.10f, alpha)));
  for (const Eigen::Vector3d& r_B : rotors_B) {
    const Eigen::Vector3d arm(r_B.x(), r_B.y(), 0.0);
    const Eigen::Matrix3d along =
        Eigen::AngleAxisd(std::atan2(arm.y(), arm.x()), Eigen::Vector3d::UnitZ())
            .toRotationMatrix();
    boxes.push_back(
        inst(trs(p + R * (0.5 * arm), R * along, {arm.norm(), 0.016 * sc, 0.012 * sc}), dark));
  }
}

}  // namespace

void SceneParts::clear() {
  for (auto* list :
       {&boxes, &cylinders, &spheres, &cones, &discs, &ghost_boxes, &ghost_cylinders}) {
    list->clear();
  }
}

void addVehicle(SceneParts& parts, const SimSample& s, const SceneInfo& scene,
                const std::array<double, 4>& rotor_angle_rad) {
  const Eigen::Matrix3d R = s.vehicles.front().q_WB.toRotationMatrix();
  const Eigen::Vector3d p = s.body.vehicles.front().p_W;
  const double d = scene.arm_length_m, sc = d / kReferenceArm_m;
  auto body = [&](const Eigen::Vector3d& t_B, const Eigen::Matrix3d& R_B,
                  const Eigen::Vector3d& size) { return trs(p + R * t_B, R * R_B, size); };
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  const auto& rotor_B = scene.rotor_positions_B_m;
  addFrame(parts.boxes, &parts.spheres, p, R, d, rotor_B, 1.0f);
  const double prop_r = 0.42 * d;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector4f hub = i == 3 ? Eigen::Vector4f(0.85f, 0.15f, 0.10f, 1.0f)
                                       : Eigen::Vector4f(0.40f, 0.42f, 0.45f, 1.0f);
    parts.cylinders.push_back(inst(body(rotor_B[i] + Eigen::Vector3d(0, 0, 0.012 * sc), I,
                                        Eigen::Vector3d(0.03, 0.03, 0.032) * sc),
                                   hub));
    const Eigen::Matrix3d spin =
        Eigen::AngleAxisd(rotor_angle_rad[i], Eigen::Vector3d::UnitZ()).toRotationMatrix();
    parts.boxes.push_back(inst(body(rotor_B[i] + Eigen::Vector3d(0, 0, 0.03 * sc), spin,
                                    {2.0 * prop_r, 0.016 * sc, 0.003 * sc}),
                               Eigen::Vector4f(0.92f, 0.92f, 0.95f, 1.0f)));
    const double w = std::abs(s.vehicles.front().rotor_speed_rad_s[i]);
    const float alpha = static_cast<float>(0.06 + 0.22 * std::min(w / 1000.0, 1.0));
    parts.discs.push_back(inst(body(rotor_B[i] + Eigen::Vector3d(0, 0, 0.03 * sc), I,
                                    {2.0 * prop_r, 2.0 * prop_r, 0.002 * sc}),
                               Eigen::Vector4f(0.85f, 0.88f, 0.95f, alpha)));
  }
}

void addPayload(SceneParts& parts, const SimSample& s, const SceneInfo& scene, double mass_radius_m,
                const PartStyle& style) {
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  const double sc = scene.arm_length_m / kReferenceArm_m;
  const Eigen::Vector3d hinge = s.body.vehicles.front().p_attachment_W, mass = s.body.p_mass_W;
  parts.spheres.push_back(inst(trs(hinge, I, Eigen::Vector3d::Constant(0.022 * sc)),
                               Eigen::Vector4f(0.25f, 0.28f, 0.33f, 1.0f)));
  const Eigen::Vector3f& lc = style.link_marker_rgb;
  const Eigen::Vector4f link_marker(lc.x(), lc.y(), lc.z(), 1.0f);
  const float link_unlit = style.link_marker ? 1.0f : 0.0f;
  if (scene.payload_kind == PayloadKind::Rod) {  // exactly the instances it always had
    parts.cylinders.push_back(inst(
        segment(hinge, mass, 0.008, true),
        style.link_marker ? link_marker : Eigen::Vector4f(0.72f, 0.72f, 0.75f, 1.0f), link_unlit));
  } else {
    // One thin cylinder per drawn segment (chain links, a taut cable, a slack cable's curve);
    // small balls at a chain's inner joints.
    const std::vector<Eigen::Vector3d> pts = payloadPolyline(s, scene);
    const Eigen::Vector4f line = style.link_marker ? link_marker
                                 : scene.payload_kind == PayloadKind::Cable
                                     ? Eigen::Vector4f(0.30f, 0.30f, 0.32f, 1.0f)
                                     : Eigen::Vector4f(0.72f, 0.72f, 0.75f, 1.0f);
    const double diameter = std::max(scene.payload_kind == PayloadKind::Cable ? 0.006 : 0.008,
                                     style.line_min_diameter_m);
    for (std::size_t i = 1; i < pts.size(); ++i) {
      if (!((pts[i] - pts[i - 1]).norm() > 1e-9) || !pts[i].allFinite()) continue;
      parts.cylinders.push_back(
          inst(segment(pts[i - 1], pts[i], diameter, true), line, link_unlit));
    }
    if (scene.payload_kind == PayloadKind::Chain) {
      const Eigen::Vector4f joint =
          style.link_marker ? link_marker : Eigen::Vector4f(0.35f, 0.37f, 0.40f, 1.0f);
      for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
        parts.spheres.push_back(
            inst(trs(pts[i], I, Eigen::Vector3d::Constant(std::max(0.016 * sc, 1.8 * diameter))),
                 joint, link_unlit));
      }
    }
  }
  const Eigen::Matrix4d ball = trs(mass, I, Eigen::Vector3d::Constant(2.0 * mass_radius_m));
  if (style.mass_marker) {
    const Eigen::Vector3f& c = style.mass_marker_rgb;
    parts.spheres.push_back(inst(ball, Eigen::Vector4f(c.x(), c.y(), c.z(), 1.0f), 1.0f));
  } else {
    parts.spheres.push_back(inst(ball, Eigen::Vector4f(0.95f, 0.62f, 0.12f, 1.0f)));
  }
}

WindArrow windArrow(const SimSample& s, const SceneInfo& scene) {
  WindArrow a;
  const Eigen::Vector3d wind = s.aero.vehicles.front().wind_W;
  a.speed_m_s = wind.norm();
  if (!(a.speed_m_s > 0.05) || !wind.allFinite() || !s.body.vehicles.front().p_W.allFinite())
    return a;
  a.visible = true;
  a.saturated = a.speed_m_s > kWindArrowFullSpeed_m_s;
  const double full_m = kWindArrowArms * scene.arm_length_m;
  const double len =
      full_m * std::min(a.speed_m_s, kWindArrowFullSpeed_m_s) / kWindArrowFullSpeed_m_s;
  const Eigen::Vector3d dir = wind / a.speed_m_s;
  // Centred above the vehicle, clear of the rotors.
  const Eigen::Vector3d centre =
      s.body.vehicles.front().p_W +
      Eigen::Vector3d(0, 0, 1.4 * scene.arm_length_m + 0.5 * scene.rod_length_m);
  a.tail_W = centre - 0.5 * len * dir;
  a.tip_W = centre + 0.5 * len * dir;
  return a;
}

void addWindArrow(SceneParts& parts, const SimSample& s, const SceneInfo& scene) {
  const WindArrow a = windArrow(s, scene);
  if (!a.visible) return;
  const double sc = scene.arm_length_m / kReferenceArm_m;
  const Eigen::Vector3d d = a.tip_W - a.tail_W;
  const double len = d.norm();
  const double head = std::min(0.10 * sc, 0.4 * len);
  const Eigen::Vector3d dir = d / std::max(len, 1e-9);
  const Eigen::Vector3d b = a.tip_W - head * dir;
  const Eigen::Vector4f col(0.15f, 0.70f, 0.95f, 1.0f);
  parts.cylinders.push_back(inst(segment(a.tail_W, b, 0.018 * sc, true), col));
  parts.cones.push_back(inst(segment(b, a.tip_W, 0.06 * sc, false), col));
}

void addGhost(SceneParts& parts, const SimSample& s, const SceneInfo& scene) {
  const Eigen::Vector3d p = s.vehicles.front().reference.p_W;
  if (!p.allFinite()) return;
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(s.vehicles.front().reference.yaw_rad, Eigen::Vector3d::UnitZ())
          .toRotationMatrix();
  const double d = scene.arm_length_m, sc = d / kReferenceArm_m;
  constexpr float kAlpha = 0.35f;
  addFrame(parts.ghost_boxes, nullptr, p, R, d, scene.rotor_positions_B_m, kAlpha);
  for (const Eigen::Vector3d& r_B : scene.rotor_positions_B_m) {
    parts.ghost_cylinders.push_back(inst(
        trs(p + R * (r_B + Eigen::Vector3d(0, 0, 0.03 * sc)), R, {0.84 * d, 0.84 * d, 0.002 * sc}),
        Eigen::Vector4f(0.55f, 0.80f, 1.0f, kAlpha)));
  }
}

DropLine dropLine(const SimSample& s, const SceneInfo& scene, const Camera& camera) {
  DropLine d;
  const Eigen::Vector3d& pv = s.body.vehicles.front().p_W;
  const Eigen::Vector3d& pm = s.body.p_mass_W;
  const Eigen::Vector3d top = pm.allFinite() && (!pv.allFinite() || pm.z() < pv.z()) ? pm : pv;
  if (!top.allFinite()) return d;
  const double g = scene.groundZ_m();
  if (!(top.z() > g + 1e-3)) return d;
  d.top_W = top;
  d.foot_W = Eigen::Vector3d(top.x(), top.y(), g);
  d.height_m = top.z() - g;
  const auto px = camera.project_px(d.foot_W);
  d.visible = !px || px->x() < 0 || px->x() > camera.width_px() || px->y() < 0 ||
              px->y() > camera.height_px();
  return d;
}

bool referencePathDrawn(const SceneInfo& scene) {
  const auto& path = scene.reference_path_W;
  for (const Eigen::Vector3d& p : path) {
    if (p.allFinite() && path.front().allFinite() && (p - path.front()).norm() > 1e-3) return true;
  }
  return false;
}

}  // namespace slungsim
