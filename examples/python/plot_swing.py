"""The abrupt stop's swing with and without alpha feedback, plotted with matplotlib from
Simulation.telemetry() (NumPy arrays; no files in between).

    PYTHONPATH=build/python python3 examples/python/plot_swing.py [-o swing.png]
"""

import argparse
import math
import sys

import slungsim


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-o", "--output", default="swing.png")
    args = parser.parse_args()
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("plot_swing.py needs matplotlib (Debian: python3-matplotlib)", file=sys.stderr)
        return 1
    fig, (ax_x, ax_alpha) = plt.subplots(2, 1, sharex=True, figsize=(8, 5.5))
    for world, label in (("abrupt-stop", "with α feedback"),
                         ("abrupt-stop-no-feedback", "without α feedback")):
        sim = slungsim.run_scenario(world)
        t = sim.telemetry()
        ax_x.plot(t["t"], t["vx"], label=label)
        ax_alpha.plot(t["t"], t["alpha"], label=label)
    ax_x.plot(t["t"], t["vx_ref"], "k--", linewidth=1, label="reference")
    for limit in (math.pi / 4, -math.pi / 4):
        ax_alpha.axhline(limit, color="grey", linestyle=":", linewidth=1)
    ax_x.set_ylabel("vx [m/s]")
    ax_alpha.set_ylabel("α [rad]")
    ax_alpha.set_xlabel("t [s]")
    ax_x.legend()
    ax_x.set_title("Abrupt stop at t = 15 s (Salazar et al. 2024, Fig. 4)")
    fig.tight_layout()
    fig.savefig(args.output, dpi=120)
    print(f"wrote {args.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
