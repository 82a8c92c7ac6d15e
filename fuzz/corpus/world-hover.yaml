# Paper Fig. 2: hover. Start at x = 3 m, z = 0 m, theta = 0.1 rad, alpha = 0.1 rad (Table 1);
# hold x_d = 2 m, z_d = 5 m under the sliding-mode controller with alpha feedback.
name: hover
description: "Paper Fig. 2 - hover from (3, 0) to (2, 5) with alpha feedback"
duration_s: 20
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
  position_m: [3, 0, 0]
  pitch_rad: 0.1
  alpha_rad: 0.1
controller:
  name: sliding-mode   # defaults: Table 1 gains k_z 0.44, k_x 0.89, k_tau 1.53; k_alpha 1
  # (no explicit gains here, so `--set controller.name=pid-cascade` switches the law cleanly)
reference:
  kind: setpoint
  position_m: [2, 0, 5]
