# Paper Fig. 4c: the same abrupt velocity change WITHOUT alpha feedback (k_alpha = 0).
name: abrupt-stop-no-feedback
description: "Paper Fig. 4c - sawtooth 0-8 m/s then abrupt stop, without alpha feedback"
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
  alpha_limit: {enabled: true, angle_rad: 0.7853981633974483}
initial:
  position_m: [3, 0, 0]             # x(0) = 3 m, z(0) = 0 m (Table 1)
  pitch_rad: 0.1
  alpha_rad: 0.1
controller:
  name: sliding-mode
  gains: {k_alpha_m_s_rad: 0.0}   # the paper's "without alpha feedback"; Table 1 gains otherwise
reference:
  kind: sawtooth-velocity
  position_m: [2, 0, 5]
  start_s: 10
  direction: [1, 0, 0]
  v_max_m_s: 8
  ramp_s: 5
  hold_s: 15
  cycles: 1
