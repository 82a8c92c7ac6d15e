# Fig. 2's hover flown on an "x" frame: the same vehicle with its four rotors turned 45 degrees
# (rotor 1 rear left, 2 front right, 3 rear right, 4 front left; 1, 2 clockwise), so every rotor
# takes part in roll and pitch (d/sqrt2 arms each). Sliding-mode controller with alpha feedback.
name: x-frame-hover
description: "Fig. 2 hover from (3, 0) to (2, 5) on an x-layout frame, with alpha feedback"
duration_s: 20
seed: 1
rates: {physics_hz: 1000, control_hz: 250, log_hz: 100}
vehicle:
  mass_kg: 0.6
  inertia_kgm2: [0.0075, 0.0075, 0.013]
  rotors: {layout: x, arm_length_m: 0.16, max_thrust_N: 4.0, motor_time_constant_s: 0.0}
payload:
  mass_kg: 0.1
  rod_length_m: 0.2
  alpha_limit: {enabled: true, angle_rad: 0.7853981633974483}
initial:
  position_m: [3, 0, 0]
  pitch_rad: 0.1
  alpha_rad: 0.1
controller:
  name: sliding-mode
reference:
  kind: setpoint
  position_m: [2, 0, 5]
