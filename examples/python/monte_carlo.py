"""A 100-run Monte Carlo over seeds with NumPy: the paper's abrupt stop with sensor noise, input
noise and Dryden turbulence, each run its own seed (its own noise and gusts), with and without
alpha feedback. Prints the distribution of the swing peak, RMS and settling time (|alpha| below
0.05 rad for good), over the seeds.

    PYTHONPATH=build/python python3 examples/python/monte_carlo.py [--runs 100]
"""

import argparse
import time

import numpy as np

import slungsim

REALISM = {"sensors.alpha_noise_rad": 0.005, "sensors.position_noise_m": 0.02,
           "input_noise.thrust_variance_N2": 0.1, "wind.turbulence.wind20ft_m_s": 4}


def swing_statistics(world, runs):
    peaks, rms, settle = np.empty(runs), np.empty(runs), np.empty(runs)
    for i in range(runs):
        sim = slungsim.Simulation(slungsim.load_scenario(world, {**REALISM, "seed": i + 1}))
        m = sim.run().metrics
        peaks[i], rms[i] = m["alpha_peak_rad"], m["alpha_rms_rad"]
        settle[i] = m["alpha_settling_time_s"] if m["alpha_settling_time_s"] is not None else np.inf
    return peaks, rms, settle


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=100)
    args = parser.parse_args()
    print(f"{args.runs} seeds per world; alpha in rad: mean ± sd [5th, 95th percentile]")
    for world in ("abrupt-stop", "abrupt-stop-no-feedback"):
        start = time.perf_counter()
        peaks, rms, settle = swing_statistics(world, args.runs)
        wall = time.perf_counter() - start
        p5, p95 = np.percentile(peaks, [5, 95])
        settled = np.isfinite(settle)
        median = f", median {np.median(settle[settled]):.1f} s" if settled.any() else ""
        print(f"{world:24s} peak {peaks.mean():.3f} ± {peaks.std(ddof=1):.3f} [{p5:.3f}, {p95:.3f}]"
              f" | rms {rms.mean():.3f} ± {rms.std(ddof=1):.3f}"
              f" | settled in {settled.mean():.0%} of runs{median}"
              f" | {args.runs * 30 / wall:.0f}x real time")


if __name__ == "__main__":
    main()
