# Settling after the paper's abrupt stop (Fig. 4b) against rod length and the alpha-feedback gain:
# 4 x 3 = 12 runs. `slungsim sweep studies/experiments/rod-length-vs-k-alpha.yaml --out out/rod`,
# then `slungsim plot-sweep out/rod/results.csv --x payload.rod_length_m
#        --y stop1_settling_time_s --hue controller.gains.k_alpha_m_s_rad -o out/rod/settling.png`.
name: rod-length-vs-k-alpha
description: "abrupt-stop settling time against rod length l and alpha-feedback gain k_alpha"
base: abrupt-stop
set:
  duration_s: 20
grid:
  payload.rod_length_m: [0.1, 0.2, 0.4, 0.8]
  controller.gains.k_alpha_m_s_rad: [0, 0.5, 1]
