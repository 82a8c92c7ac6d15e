# The paper's abrupt stop (Fig. 4b) with a long line instead of the 0.2 m rod: a 3 m rope of six
# rigid links on ball joints (30 g of line spread along it) carrying the 0.1 kg load. The
# sliding-mode law feeds back alpha, the rope's direction at the attachment; its plant model is
# the load at 3 m. Compare with long-cable-abrupt-stop-no-feedback.
name: long-cable-abrupt-stop
description: "Abrupt stop with a 3 m, 6-link rope (load 0.1 kg), with alpha feedback"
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
reference:
  kind: sawtooth-velocity
  position_m: [2, 0, 5]
  start_s: 10
  direction: [1, 0, 0]
  v_max_m_s: 8
  ramp_s: 5
  hold_s: 25
  cycles: 1
