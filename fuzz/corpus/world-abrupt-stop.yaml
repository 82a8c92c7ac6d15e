# Paper Fig. 4a/4b: abrupt velocity change WITH alpha feedback. After 10 s of hover at (2, 5)
# the velocity reference ramps from 0 to 8 m/s in 5 s, then drops to 0 at once (t = 15 s).
name: abrupt-stop
description: "Paper Fig. 4b - sawtooth 0-8 m/s in 5 s then abrupt stop, with alpha feedback"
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
  name: sliding-mode   # defaults: Table 1 gains k_z 0.44, k_x 0.89, k_tau 1.53; k_alpha 1
  # (no explicit gains here, so `--set controller.name=pid-cascade` switches the law cleanly)
reference:
  kind: sawtooth-velocity
  position_m: [2, 0, 5]
  start_s: 10
  direction: [1, 0, 0]
  v_max_m_s: 8
  ramp_s: 5
  hold_s: 15
  cycles: 1
