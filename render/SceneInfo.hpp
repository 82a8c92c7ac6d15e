#pragma once
// Static things about a run that the renderer needs before the first sample.

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "engine/Params.hpp"

namespace slungsim {

struct SceneInfo {
  std::string scenario_name;
  std::string controller_name;
  /// Attachment to the load along the payload when straight (rod: hinge to mass centre; chain:
  /// the links' total; cable: its length): the cameras frame this much below the vehicle.
  double rod_length_m = 0.2;
  double arm_length_m = 0.16;  ///< the vehicle's size (CoM to a rotor of the "+" layout)
  /// Rotor hubs in the body frame, rotor 1..4, as the physics applies them (the layout); the
  /// default is the paper's "+" with 0.16 m arms.
  std::array<Eigen::Vector3d, 4> rotor_positions_B_m{
      Eigen::Vector3d(0, 0.16, 0), Eigen::Vector3d(0, -0.16, 0), Eigen::Vector3d(-0.16, 0, 0),
      Eigen::Vector3d(0.16, 0, 0)};
  double hinge_offset_m = 0.0;  ///< hinge below the CoM along -z_B
  double mass_radius_m = 0.0;   ///< drawn radius of the slung mass; 0 = a default visual size
  std::vector<Eigen::Vector3d> reference_path_W;  ///< sampled reference positions, whole run [m]
  /// Box around every vehicle and mass position of the flight, when known in advance (replay).
  /// The cameras no longer use it (they frame a look-ahead window the live render has too, so
  /// that both frame alike: CameraRig.hpp); kept for what reads a run's extent.
  bool has_flight_extent = false;
  Eigen::Vector3d flight_lo_W = Eigen::Vector3d::Zero(), flight_hi_W = Eigen::Vector3d::Zero();
  double reference_yaw_rad = 0.0;  ///< replay: the ghost's yaw (telemetry has no yaw_ref)

  // The payload's kind (a rod unless told otherwise: runs from before payloads were data).
  PayloadKind payload_kind = PayloadKind::Rod;
  int payload_links = 1;        ///< links of a chain (1 for a rod or a cable)
  double cable_length_m = 0.0;  ///< kind cable: the line's unstretched length

  /// The ground plane with contact (GroundParams); without it the grid is drawn at z = 0 and
  /// nothing touches it.
  bool ground_enabled = false;
  double ground_height_m = 0.0;
  double vehicle_contact_radius_m = 0.05;  ///< the vehicle's contact sphere about its CoM
  double load_contact_radius_m = 0.01;     ///< the load's contact sphere about its centre
  /// z of the drawn ground: height_m with a ground, else 0.
  double groundZ_m() const { return ground_enabled ? ground_height_m : 0.0; }
};

}  // namespace slungsim
