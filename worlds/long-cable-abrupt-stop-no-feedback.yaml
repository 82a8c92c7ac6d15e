# The long-rope abrupt stop of long-cable-abrupt-stop.yaml WITHOUT alpha feedback (k_alpha = 0):
# the same Table 1 gains otherwise, so the difference is the feedback alone.
name: long-cable-abrupt-stop-no-feedback
description: "Abrupt stop with a 3 m, 6-link rope (load 0.1 kg), without alpha feedback"
duration_s: 40
seed: 1
rates: {physics_hz: 1000, control_hz: 250, log_hz: 100}
vehicle:
  mass_kg: 0.6
  inertia_kgm2: [0.0075, 0.0075, 0.013]
  rotors: {arm_length_m: 0.16, max_thrust_N: 4.0, motor_time_constant_s: 0.0}
payload:
  kind: chain
  links: 6
  length_m: 3.0
  line_mass_kg: 0.03
  mass_kg: 0.1
initial:
  position_m: [3, 0, 0]
  pitch_rad: 0.1
  alpha_rad: 0.1
controller:
  name: sliding-mode
  gains: {k_alpha_m_s_rad: 0.0}
reference:
  kind: sawtooth-velocity
  position_m: [2, 0, 5]
  start_s: 10
  direction: [1, 0, 0]
  v_max_m_s: 8
  ramp_s: 5
  hold_s: 25
  cycles: 1
