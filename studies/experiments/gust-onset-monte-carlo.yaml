# Peak swing in hover under one 1-cosine side-on gust of random onset, length and strength, over
# sensor-noise seeds: 100 draws x 5 seeds = 500 runs (common random numbers: every seed sees the
# same 100 gusts). 7 s with --jobs 2 on this 2-core machine: peak alpha 0.10 / 0.19 / 0.30 rad
# (mean) for 4 / 8 / 12 m/s gusts.
name: gust-onset-monte-carlo
description: "hover: peak swing over random 1-cosine gusts (onset, amplitude) and noise seeds"
base: hover
set:
  duration_s: 12
  sensors.alpha_noise_rad: 0.005
  # the outdoor worlds' drag: without it the gust pushes on nothing and the swing never sees it
  drag: {vehicle_cd_area_m2: [0.015, 0.015, 0.04], rotor_drag_N_s_m: [0.25, 0.25, 0.0],
         mass_cd: 0.47, mass_diameter_m: 0.06}
  wind.gusts: [{shape: return_to_zero, onset_s: 2, duration_s: 1, amplitude_m_s: [6, 0, 0]}]
random:
  count: 100
  seed: 2024
  keys:
    wind.gusts.0.onset_s: {uniform: [2, 8]}
    wind.gusts.0.duration_s: {log_uniform: [0.3, 3]}
    wind.gusts.0.amplitude_m_s: {choice: [[4, 0, 0], [8, 0, 0], [12, 0, 0]]}
seeds: 5
