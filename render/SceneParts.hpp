#pragma once
// The mesh instances of one frame, built from the sample and the vehicle's parameters (arm
// length, rod length, hinge offset, bob radius): the quadrotor (body, arms, hubs, turning blades,
// translucent rotor discs), the rod (chain links, cable) and mass, the wind arrow and the
// optional ghost at the reference. Sizes scale with the arm length (the parts were drawn for
// d = 0.16 m). Include only from render/*.cpp.

#include <Eigen/Core>
#include <array>
#include <vector>

#include "engine/SimSample.hpp"
#include "render/Camera.hpp"
#include "render/InstancedMesh.hpp"
#include "render/SceneInfo.hpp"

namespace slungsim {

/// Instances per primitive. Rotor discs and the ghost are translucent: drawn after the opaque
/// parts without depth writes.
struct SceneParts {
  std::vector<MeshInstance> boxes, cylinders, spheres, cones, discs;
  std::vector<MeshInstance> ghost_boxes, ghost_cylinders;

  void clear();
  /// Calls f(instance, z_lo) for every part of the vehicle and payload (what FXAA filters):
  /// unit primitives lie in [-0.5, 0.5]^3, cones in [-0.5, 0.5]^2 x [z_lo = 0, 1].
  template <typename F>
  void forEachFiltered(F&& f) const {
    for (const auto* list : {&boxes, &cylinders, &spheres, &discs}) {
      for (const MeshInstance& m : *list) f(m, -0.5);
    }
    for (const MeshInstance& m : cones) f(m, 0.0);
  }
};

struct PartStyle {
  bool mass_marker = false;  ///< the mass unlit in mass_marker_rgb (tests find it by colour)
  Eigen::Vector3f mass_marker_rgb{1.0f, 0.0f, 1.0f};
  bool link_marker = false;  ///< the rod / links / cable (and joints) unlit in link_marker_rgb
  Eigen::Vector3f link_marker_rgb{0.0f, 1.0f, 1.0f};
  /// A chain's or a cable's segments are drawn at least this thick, so that a payload metres
  /// long stays visible from as far as the camera frames it (the rod keeps its 8 mm) [m].
  double line_min_diameter_m = 0.0;
};

/// The quadrotor at the sample's pose, blades at `rotor_angle_rad`, discs by rotor speed.
void addVehicle(SceneParts& parts, const SimSample& s, const SceneInfo& scene,
                const std::array<double, 4>& rotor_angle_rad);
/// Hinge ball, rod and mass; a chain as a cylinder per link with balls at its joints; a cable as
/// one segment when taut and its sagging curve when slack (render/PayloadShape.hpp).
void addPayload(SceneParts& parts, const SimSample& s, const SceneInfo& scene, double mass_radius_m,
                const PartStyle& style);
/// The wind arrow (see windArrow()).
void addWindArrow(SceneParts& parts, const SimSample& s, const SceneInfo& scene);
/// A translucent, level copy of the frame and rotors at the reference position and yaw.
void addGhost(SceneParts& parts, const SimSample& s, const SceneInfo& scene);

/// The wind arrow above the vehicle: length proportional to the wind speed at the vehicle up to
/// kWindArrowFullSpeed_m_s, then constant (the HUD labels it with the speed, so a saturated arrow
/// still says how strong the wind is). Its longest is kWindArrowArms arm lengths, so it stays in
/// the chase camera's frame at any speed.
struct WindArrow {
  bool visible = false;
  bool saturated = false;
  double speed_m_s = 0.0;
  Eigen::Vector3d tail_W = Eigen::Vector3d::Zero(), tip_W = Eigen::Vector3d::Zero();
};
inline constexpr double kWindArrowFullSpeed_m_s = 10.0;
inline constexpr double kWindArrowArms = 4.0;
WindArrow windArrow(const SimSample& s, const SceneInfo& scene);

/// The ground cue: when the ground right below the lowest body (the load, or the vehicle if it
/// is lower) is off-screen, a vertical line from that body down to the ground, labelled with
/// the height (the HUD places the label where the line leaves the image). Not drawn when that
/// ground point is in view (the shadow blob shows the height then) or the body is not above the
/// ground.
struct DropLine {
  bool visible = false;
  Eigen::Vector3d top_W = Eigen::Vector3d::Zero(), foot_W = Eigen::Vector3d::Zero();
  double height_m = 0.0;  ///< top above the drawn ground (SceneInfo::groundZ_m)
};
DropLine dropLine(const SimSample& s, const SceneInfo& scene, const Camera& camera);

/// Whether the reference has any extent to draw as a path (not one repeated point).
bool referencePathDrawn(const SceneInfo& scene);

}  // namespace slungsim
