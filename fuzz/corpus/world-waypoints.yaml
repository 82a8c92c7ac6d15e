# A hover vehicle flying three timed waypoints (reference.kind: waypoints), yaw per waypoint or held.
name: waypoints
description: "three waypoints joined by the minimum-jerk spline"
duration_s: 12
rates: {physics_hz: 1000, control_hz: 250, log_hz: 100}
initial:
  position_m: [0, 0, 5]
reference:
  kind: waypoints
  yaw_rad: 0.1
  waypoints:
    - {t_s: 1, position_m: [0, 0, 5]}
    - {t_s: 5, position_m: [2, 0, 5.5], yaw_rad: 0.5}
    - {t_s: 10, position_m: [3, 1, 5]}
