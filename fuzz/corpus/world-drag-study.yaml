# Base world of the drag-effect study (`slungsim study drag`, worlds/DragStudy.hpp). The paper
# (Sec. 4) remarks that drag on the slung mass, absent from its model, acted as negative feedback
# and damped the swing in the outdoor flights. This world gives the two excitations the study
# fits a decay rate to, in ONE run:
#   1. "initial swing": hover at the setpoint from alpha(0) = 0.3 rad, t in [0, 8) s;
#   2. "abrupt stop": the paper's 0-8 m/s sawtooth ramp (8-13 s) and its stop at 13 s,
#      swing fitted over [13, 25] s.
# The study overrides, per case: drag.mass_diameter_m (C_d*A = mass_cd * pi D^2 / 4, with the
# C_d = 0.47 of a sphere kept from this file), wind.mean.speed_m_s (direction from this file:
# from +x, a headwind for the +x flight, as in the outdoor worlds) and
# controller.gains.k_alpha_m_s_rad. Run alone, it is the 60 mm payload in calm air.
# [choice] Only the payload drags: vehicle body, rotor and rod drag are off so that C_d*A of the
# mass is the one variable; no gusts or turbulence, so the decay is not masked by forcing.
name: drag-study
description: "Drag study base - hover from alpha(0) = 0.3 rad, then 0-8 m/s ramp and abrupt stop; payload drag only"
duration_s: 25
seed: 1
rates: {physics_hz: 1000, control_hz: 250, log_hz: 100}
vehicle:
  mass_kg: 0.6                      # M (Table 1)
  inertia_kgm2: [0.0075, 0.0075, 0.013]
  rotors: {arm_length_m: 0.16, max_thrust_N: 4.0, motor_time_constant_s: 0.0}
payload:
  mass_kg: 0.1                      # m (Table 1)
  rod_length_m: 0.2                 # l (Table 1)
  alpha_limit: {enabled: true, angle_rad: 0.7853981633974483}
initial:
  position_m: [2, 0, 5]             # start at the setpoint: the swing is the only excitation
  pitch_rad: 0
  alpha_rad: 0.3                    # the "initial swing"
controller:
  name: sliding-mode
  gains: {k_z_N: 0.44, k_x_m_s2: 0.89, k_tau_Nm: 1.53, k_alpha_m_s_rad: 1.0}
reference:
  kind: sawtooth-velocity
  position_m: [2, 0, 5]
  start_s: 8
  direction: [1, 0, 0]
  v_max_m_s: 8
  ramp_s: 5
  hold_s: 12
  cycles: 1
wind:
  mean: {speed_m_s: 0, from_azimuth_deg: 0}
drag:
  mass_cd: 0.47                     # sphere
  mass_diameter_m: 0.06             # 60 mm: C_d*A = 1.33e-3 m^2
