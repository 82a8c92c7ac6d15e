# Crosswind hover (not in the paper): hold (2, 0, 5) in an 8 m/s wind blowing across the flight
# axis, from +y (from_azimuth_deg 90: the air moves along -y), with light Dryden turbulence. The
# rod's second hinge (beta, y-z plane) is unlocked so that the payload can swing downwind - in
# the paper it is locked by a bearing, and a crosswind would then only load the lateral loop.
# If the vehicle held still, the mass would hang at tan(beta) = F_drag / (m g) with
# F_drag = 1/2 rho C_d A V^2 (0.05 rad for the 60 mm sphere alone, more with the rod).
# Measured under the default sliding-mode controller: the run completes but the vehicle does
# NOT hold position: the lateral loop (same structure as the paper's x loop; not in the paper)
# saturates at k_y pi/2 = 1.4 m/s^2 (~1 N) with no integral action, against ~2.3 N of body and
# rotor drag, so the vehicle drifts downwind (y = -41 m after 30 s), which also lowers its
# airspeed. In addition, beta feedback (k_beta = 1) makes y_d absorb k_beta * int(beta) dt, so
# any steady beta is a steady downwind velocity command: the paper's alpha/beta feedback has
# no notion of a non-zero swing equilibrium.
# Drag as in outdoor-sawtooth.yaml.
name: crosswind-hover
description: "Hover at (2, 0, 5) in an 8 m/s crosswind from +y with Dryden turbulence; beta hinge free"
duration_s: 30
seed: 1
rates: {physics_hz: 1000, control_hz: 250, log_hz: 100}
vehicle:
  mass_kg: 0.6                      # M (Table 1)
  inertia_kgm2: [0.0075, 0.0075, 0.013]
  rotors: {arm_length_m: 0.16, max_thrust_N: 4.0, motor_time_constant_s: 0.0}
payload:
  mass_kg: 0.1                      # m (Table 1)
  rod_length_m: 0.2                 # l (Table 1)
  beta_enabled: true
  alpha_limit: {enabled: true, angle_rad: 0.7853981633974483}
initial:
  position_m: [2, 0, 5]
  pitch_rad: 0
  alpha_rad: 0
controller:
  name: sliding-mode
  gains: {k_z_N: 0.44, k_x_m_s2: 0.89, k_tau_Nm: 1.53, k_alpha_m_s_rad: 1.0}
reference:
  kind: setpoint
  position_m: [2, 0, 5]
wind:
  mean: {speed_m_s: 8, from_azimuth_deg: 90}
  turbulence: {wind20ft_m_s: 4, altitude_m: 5}   # light: sigma_u ~ 0.8 m/s
drag:
  vehicle_cd_area_m2: [0.015, 0.015, 0.04]
  rotor_drag_N_s_m: [0.25, 0.25, 0.0]
  mass_cd: 0.47
  mass_diameter_m: 0.06
  rod_cd: 1.2
  rod_diameter_m: 0.004
