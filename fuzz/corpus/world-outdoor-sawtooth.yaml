# Paper Figs. 8-9 / Table 2: the outdoor flights. The paper reports wind of 10 m/s from the East
# with gusts to 20 m/s and flies the 0-8 m/s sawtooth velocity reference repeatedly, WITH alpha
# feedback; it notes that drag on the slung mass (absent from its model) damped the swing.
#
# Compass mapping [choice]: the world has no compass. We read world +x as East and the flights as
# going East, i.e. forward INTO the wind: "10 m/s from the East" = from_azimuth_deg 0 (from +x),
# a headwind, air velocity (-10, 0, 0) m/s. Reason: alpha lives in the x-z plane (the rod's second
# hinge is locked in the paper), so a head/tail wind is the reading in which the wind and the
# payload drag act on the swing the paper measured; a pure crosswind would only load the lateral
# loop (see crosswind-hover.yaml for that case). Flying into the wind is also the harder case for
# the longitudinal loop (airspeed up to 18 m/s at the end of each ramp).
#
# Gusts [choice]: "gusts 20 m/s" = peaks of +10 m/s over the mean, along the mean wind; three
# MIL-F-8785C 1-cosine return-to-zero gusts (ramp 1.5 s, so 3 s long), timed during a ramp, at a
# stop and in a hold. Dryden turbulence with W20 = 10 m/s at 5 m (sigma_u = sigma_v = 1.9 m/s,
# sigma_w = 1.0 m/s), seeded. Power-law shear (open terrain, 1/7) with the 10 m/s at the 5 m
# flight altitude, so the take-off from z = 0 starts in calm air.
#
# Drag [choice], typical of a 0.6 kg quadrotor with 0.16 m arms and a 0.1 kg payload:
# body C_d*A (0.015, 0.015, 0.04) m^2 (front/side, top), rotor drag 0.25 N s/m horizontally
# (~0.4 1/s mass-normalised, Faessler et al. 2018 order of magnitude), payload a 60 mm sphere
# (C_d 0.47, C_d*A = 1.33e-3 m^2) on a 4 mm rod (C_d 1.2).
#
# Result under the default sliding-mode controller (measured): the run completes, but the
# controller CANNOT hold this case. With the Table 1 gains its position term saturates at
# k_x pi/2 = 1.4 m/s^2 (~1 N on 0.7 kg) and it has no integral action, while the 10 m/s wind
# pushes ~3 N on the vehicle (body + rotor drag): the vehicle balances the drag only by drifting
# downwind (~1 m/s) and ends at x = -58 m while the reference ends at +62 m. Peak |alpha|
# 0.67 rad (vs 0.85 rad without alpha feedback, outdoor-sawtooth-no-feedback.yaml).
name: outdoor-sawtooth
description: "Paper Figs. 8-9 - outdoor: 10 m/s headwind, gusts to 20 m/s, Dryden, repeated 0-8 m/s sawtooth, with alpha feedback"
duration_s: 45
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
  gains: {k_z_N: 0.44, k_x_m_s2: 0.89, k_tau_Nm: 1.53, k_alpha_m_s_rad: 1.0}
reference:
  kind: sawtooth-velocity
  position_m: [2, 0, 5]
  start_s: 10                       # hover 10 s, then ramps 10-15, 25-30, 35-40 s (stops at 15, 25, 35)
  direction: [1, 0, 0]              # East = +x, into the wind
  v_max_m_s: 8                      # 0-8 m/s (~29 km/h, Table 2)
  ramp_s: 5
  hold_s: 5
  cycles: 3
wind:
  mean: {speed_m_s: 10, from_azimuth_deg: 0}   # 10 m/s from the East (+x): air moves along -x
  shear: {kind: power_law, exponent: 0.142857142857, reference_height_m: 5}
  gusts:
    - {shape: return_to_zero, onset_s: 12, duration_s: 1.5, amplitude_m_s: [-10, 0, 0]}
    - {shape: return_to_zero, onset_s: 23.5, duration_s: 1.5, amplitude_m_s: [-10, 0, 0]}
    - {shape: return_to_zero, onset_s: 31, duration_s: 1.5, amplitude_m_s: [-10, 0, 0]}
  turbulence: {wind20ft_m_s: 10, altitude_m: 5}
drag:
  air_density_kg_m3: 1.225
  vehicle_cd_area_m2: [0.015, 0.015, 0.04]
  rotor_drag_N_s_m: [0.25, 0.25, 0.0]
  mass_cd: 0.47
  mass_diameter_m: 0.06
  rod_cd: 1.2
  rod_diameter_m: 0.004
