# Peak swing in hover under one 1-cosine side-on gust of random onset, length and strength, over
# sensor-noise seeds: 100 draws x 5 seeds = 500 runs (common random numbers: every seed sees the
# same 100 gusts). Takes about a minute on 2 cores.
name: gust-onset-monte-carlo
description: "hover: peak swing over random 1-cosine gusts (onset, amplitude) and noise seeds"
base: hover
set:
  duration_s: 12
  sensors.alpha_noise_rad: 0.005
  wind.gusts: [{shape: return_to_zero, onset_s: 2, duration_s: 1, amplitude_m_s: [6, 0, 0]}]
random:
  count: 100
  seed: 2024
  keys:
    wind.gusts.0.onset_s: {uniform: [2, 8]}
    wind.gusts.0.duration_s: {log_uniform: [0.3, 3]}
    wind.gusts.0.amplitude_m_s: {choice: [[4, 0, 0], [8, 0, 0], [12, 0, 0]]}
seeds: 5
