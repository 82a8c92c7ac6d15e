# Open-loop physics experiment: the vehicle holds hover thrust with zero torque while the mass
# swings from 0.05 rad. With the hinge at the CoM the base recoils and the period is
# 2 pi / sqrt((g/l)(M+m)/M) = 0.8306 s, not 2 pi sqrt(l/g) = 0.8971 s.
name: free-swing
description: "Open loop: hover thrust, no torque, free swing of the mass (recoiling-base period)"
duration_s: 10
rates: {physics_hz: 1000, control_hz: 250, log_hz: 1000}
vehicle:
  rotors: {max_thrust_N: 10.0}
initial:
  position_m: [0, 0, 10]
  pitch_rad: 0
  alpha_rad: 0.05
controller:
  name: constant
  gains: {hover_thrust_fraction: 1.0}
reference:
  kind: setpoint
  position_m: [0, 0, 10]
