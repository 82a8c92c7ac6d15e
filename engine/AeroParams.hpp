#pragma once
// Parameters of the aerodynamic force fields (issue 3): wind (mean, gusts, Dryden turbulence,
// altitude shear) and drag (vehicle body, slung mass, rod, rotor drag). Plain structs, SI units
// and frames in every name, a default on every field; the scenario loader fills them from YAML
// keys spelled exactly like the fields (wind.mean.speed_m_s, drag.mass_diameter_m, ...).
// Everything defaults to "off": a default AeroParams builds no fields (see engine/AERO.md).
//
// Conventions (engine/AERO.md):
//  - from_azimuth_deg: the direction the wind blows FROM, as a mathematical angle in the world
//    x–y plane, 0° = from +x, 90° = from +y (counter-clockwise seen from above, z up). It is not
//    a compass bearing. A wind from azimuth a blows along -(cos a, sin a, 0): from_azimuth_deg = 0
//    is a headwind for flight along +x.
//  - v_rel = v_body - v_wind: drag opposes motion relative to the air.

#include <Eigen/Core>
#include <optional>
#include <string_view>
#include <vector>

#include "engine/EnumNames.hpp"

namespace slungsim {

/// Mean (steady) wind: either a full vector or a horizontal speed plus the direction it blows
/// from. Giving both is rejected by validate().
struct MeanWindParams {
  Eigen::Vector3d velocity_W_m_s = Eigen::Vector3d::Zero();  ///< air velocity, world [m/s]
  double speed_m_s = 0.0;                                    ///< horizontal wind speed [m/s], >= 0
  double from_azimuth_deg = 0.0;  ///< direction it blows FROM, 0° = from +x, 90° = from +y [deg]

  /// The mean air velocity these fields describe [m/s, world].
  Eigen::Vector3d resolvedVelocity_W_m_s() const;
  bool enabled() const { return speed_m_s != 0.0 || !velocity_W_m_s.isZero(0.0); }
};

/// MIL-F-8785C discrete gust shapes.
enum class GustShape {
  RampHold,      ///< "ramp_hold": V_m/2 (1 - cos(pi t/d)) for 0 <= t <= d, then V_m
  ReturnToZero,  ///< "return_to_zero": V_m/2 (1 - cos(pi t/d)) for 0 <= t <= 2d, then 0
};
std::string_view toString(GustShape shape);
std::optional<GustShape> gustShapeFromString(std::string_view text);  ///< nullopt if unknown

/// One discrete 1-cosine gust, uniform in space, defined in time. Its ramp time d (time from
/// onset to peak, MIL-F-8785C's gust length d_m) is given either directly (duration_s) or as a
/// length (length_m) crossed at reference_airspeed_m_s: d = length_m / reference_airspeed_m_s.
/// Give exactly one of duration_s and length_m.
struct GustParams {
  GustShape shape = GustShape::RampHold;
  double onset_s = 0.0;                  ///< gust starts [s], >= 0
  double duration_s = 0.0;               ///< ramp time d, onset to peak [s]; 0 = use length_m
  double length_m = 0.0;                 ///< gust length d_m [m]; 0 = use duration_s
  double reference_airspeed_m_s = 10.0;  ///< speed through the gust, for length_m only [m/s]
  Eigen::Vector3d amplitude_W_m_s = Eigen::Vector3d::Zero();  ///< peak V_m, world [m/s]

  double resolvedDuration_s() const;  ///< d [s] (call validate() first)
};

/// Dryden turbulence (MIL-F-8785C / MIL-HDBK-1797 low-altitude model, h < 1000 ft). Enabled
/// when wind20ft_m_s > 0 or any sigma_m_s component > 0. Axes (u, v, w): u along the horizontal
/// mean wind (world +x when the mean wind is calm), w up, v = w x u.
struct DrydenParams {
  double wind20ft_m_s = 0.0;  ///< W20: mean wind speed at 20 ft (6.096 m) [m/s]; sets sigma
  double altitude_m = 5.0;    ///< h for the MIL formulas [m]; clamped to >= 10 ft (3.048 m)
  Eigen::Vector3d sigma_m_s = Eigen::Vector3d::Zero();  ///< explicit (u, v, w) RMS [m/s]; 0 = MIL
  Eigen::Vector3d scale_length_m =
      Eigen::Vector3d::Zero();    ///< explicit (L_u, L_v, L_w) [m]; 0 = MIL
  double airspeed_m_s = 0.0;      ///< V in L/V (frozen turbulence) [m/s]; 0 = mean wind speed
  double min_airspeed_m_s = 1.0;  ///< floor on V, for hover [m/s], > 0

  bool enabled() const { return wind20ft_m_s > 0.0 || (sigma_m_s.array() > 0.0).any(); }
};

enum class ShearKind {
  None,         ///< "none": the mean wind is uniform in height
  PowerLaw,     ///< "power_law": (z / z_ref)^exponent
  Logarithmic,  ///< "logarithmic": ln(z / z0) / ln(z_ref / z0)
};
/// The shear kinds' names (wind.shear.kind), one table for the loader, the writer and toString.
inline constexpr EnumNames<ShearKind, 3> kShearKindNames = {{
    {ShearKind::None, "none"},
    {ShearKind::PowerLaw, "power_law"},
    {ShearKind::Logarithmic, "logarithmic"},
}};
std::string_view toString(ShearKind kind);
std::optional<ShearKind> shearKindFromString(std::string_view text);  ///< nullopt if unknown

/// Altitude shear: scales the MEAN wind only (not gusts or turbulence) by a factor of the height
/// z = p_W.z() above the ground plane z = 0; the factor is 1 at reference_height_m, 0 at and
/// below the ground (power law) or the roughness length (logarithmic).
struct ShearParams {
  ShearKind kind = ShearKind::None;
  double exponent = 1.0 / 7.0;       ///< power-law exponent [-], >= 0 (1/7: open terrain)
  double reference_height_m = 10.0;  ///< height where the mean wind is as given [m], > 0
  double roughness_length_m =
      0.03;  ///< z0 of the log profile [m], 0 < z0 < reference (0.03: grass)
};

struct WindParams {
  MeanWindParams mean;
  std::vector<GustParams> gusts;
  DrydenParams turbulence;
  ShearParams shear;

  bool enabled() const { return mean.enabled() || !gusts.empty() || turbulence.enabled(); }
  /// Throws std::invalid_argument naming the field ("wind.gusts[1].duration_s must be > 0").
  void validate() const;
};

/// Drag models. A part is on when its area / diameter / coefficients are non-zero; the drag
/// coefficients alone have typical defaults and switch nothing on.
struct DragParams {
  double air_density_kg_m3 = 1.225;  ///< rho [kg/m^3] (ISA sea level), > 0
  /// Vehicle body C_d*A per body axis (x, y, z) [m^2]: F_B = -1/2 rho |v_rel| diag(CdA) v_rel_B.
  Eigen::Vector3d vehicle_cd_area_B_m2 = Eigen::Vector3d::Zero();
  double mass_cd = 0.47;         ///< slung-mass drag coefficient [-] (sphere)
  double mass_diameter_m = 0.0;  ///< slung-mass (sphere) diameter [m]; 0 = no mass drag
  double rod_cd = 1.2;           ///< rod drag coefficient in cross-flow [-] (circular cylinder)
  double rod_diameter_m = 0.0;   ///< rod diameter [m]; 0 = no rod drag
  /// Linear rotor drag D (x, y, z) [N s/m]: F_W = -R diag(D) R^T v_rel. (A mass-normalised D in
  /// 1/s, as in Faessler et al. 2018, times the vehicle mass.)
  Eigen::Vector3d rotor_drag_coefficients_B_N_s_m = Eigen::Vector3d::Zero();

  bool vehicleEnabled() const { return !vehicle_cd_area_B_m2.isZero(0.0); }
  bool massEnabled() const { return mass_diameter_m > 0.0 && mass_cd > 0.0; }
  bool rodEnabled() const { return rod_diameter_m > 0.0 && rod_cd > 0.0; }
  bool rotorEnabled() const { return !rotor_drag_coefficients_B_N_s_m.isZero(0.0); }
  bool enabled() const {
    return vehicleEnabled() || massEnabled() || rodEnabled() || rotorEnabled();
  }
  void validate() const;  ///< throws std::invalid_argument naming the field ("drag.rod_cd ...")
};

struct AeroParams {
  WindParams wind;
  DragParams drag;

  bool enabled() const { return wind.enabled() || drag.enabled(); }
  void validate() const {
    wind.validate();
    drag.validate();
  }
};

}  // namespace slungsim
