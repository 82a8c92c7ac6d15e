# The drag-effect study (`slungsim study drag`) as an experiment: 5 payload sizes x 3 mean wind
# speeds x 2 alpha-feedback gains = 30 runs of worlds/drag-study.yaml, each keeping its telemetry
# (the decay fit needs alpha(t)). `study drag` builds exactly these runs in code from its
# options (DragStudy::experiment; a test checks the two agree) and fits the decay rates; this
# file runs the same sweep by hand: `slungsim sweep studies/experiments/drag-study.yaml --out D`.
# The diameters are the spheres of C_d*A = 0, 5e-4, 1e-3, 2e-3, 5e-3 m^2 at the world's
# C_d = 0.47: D = sqrt(4 C_d*A / (pi C_d)), written to the last digit so the run ids match.
name: drag-study
description: "swing decay vs payload C_d*A, wind speed and k_alpha (the drag-effect study)"
base: drag-study
grid:
  drag.mass_diameter_m: [0, 0.03680367038725319, 0.05204824980676252, 0.07360734077450638, 0.11638342467781129]
  wind.mean.speed_m_s: [0, 5, 10]
  controller.gains.k_alpha_m_s_rad: [0, 1]
outputs: [summary, telemetry]
