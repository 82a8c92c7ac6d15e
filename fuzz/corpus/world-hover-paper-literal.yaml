# Paper Fig. 2 with every sliding surface at the literal slope 1 (lambda_theta = 1): the attitude
# loop is then slower than the 0.83 s swing and the alpha feedback pumps the swing (MODEL.md).
name: hover-paper-literal
description: "Paper Fig. 2 with the paper-literal preset (all surface slopes 1)"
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
  preset: paper-literal
reference:
  kind: setpoint
  position_m: [2, 0, 5]
