# Lift-off on a slack cable, the classic transient: the 0.1 kg load rests on the ground under the
# vehicle, which hovers 1 m up on a 1.5 m inextensible cable, so the line starts slack. Asked to
# climb to 3 m, the vehicle rises alone until the line comes taut (a jerk: the tension spikes and
# the load is snatched off the ground), then carries the load up. Sliding-mode law with alpha
# feedback on the cable's direction at the attachment.
name: slack-cable-liftoff
description: "Lift a load off the ground on a slack 1.5 m cable: the taut-line jerk"
duration_s: 15
seed: 1
rates: {physics_hz: 1000, control_hz: 250, log_hz: 100}
vehicle:
  mass_kg: 0.6
  inertia_kgm2: [0.0075, 0.0075, 0.013]
  rotors: {arm_length_m: 0.16, max_thrust_N: 4.0, motor_time_constant_s: 0.0}
payload:
  kind: cable
  length_m: 1.5
  mass_kg: 0.1
  bob_radius_m: 0.05
ground: {enabled: true, height_m: 0.0, friction: 0.8, restitution: 0.0}
initial:
  position_m: [0, 0, 1.0]
  pitch_rad: 0.0
  alpha_rad: 0.0
  load_distance_m: 0.95           # the load's centre 5 cm above the ground: resting on it
controller:
  name: sliding-mode
reference:
  kind: setpoint
  position_m: [1, 0, 3]
