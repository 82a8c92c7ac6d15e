"""Python bindings: speed of a Python controller against the C++ law, the cost of one
Simulation.step() call, and of telemetry(), all measured in the same run on the same world
(the paper's 30 s abrupt stop, physics 1000 Hz, control 250 Hz). Median of --repeat runs.

    PYTHONPATH=build/python python3 bench/python_bench.py [--repeat 5]
"""

import argparse
import pathlib
import platform
import statistics
import sys
import time

import slungsim

ROOT = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "python" / "tests"))
sys.path.insert(0, str(ROOT / "examples" / "python"))
from pd_controller import CascadedPD  # noqa: E402
from sliding_mode_law import SlidingModeLaw  # noqa: E402


def median_time(make_and_run, repeat):
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        make_and_run()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    sc = slungsim.load_scenario("abrupt-stop")
    plant = sc.plant
    duration_s = sc.duration_s

    def fly(controller):
        return lambda: slungsim.Simulation(sc, controller).run()

    hover = (plant.total_mass_kg * plant.gravity_m_s2, (0.0, 0.0, 0.0))
    rows = [("C++ sliding-mode law (baseline)", fly(None)),
            ("C++ constant law (hover thrust)", fly("constant")),
            ("Python law returning the same constant", fly(lambda o, r: hover)),
            ("Python cascaded PD (examples/python)", fly(CascadedPD(plant))),
            ("Python sliding-mode law (tests)", fly(SlidingModeLaw(plant)))]
    print(f"machine: {platform.processor() or platform.machine()}, Python {platform.python_version()},"
          f" slungsim {slungsim.__version__}; abrupt-stop, {duration_s:.0f} s, 250 Hz control")
    print("| what | wall time | × real time | vs C++ law |")
    print("|---|---|---|---|")
    base = None
    for label, run in rows:
        t = median_time(run, args.repeat)
        base = base or t
        print(f"| {label} | {t * 1e3:.1f} ms | {duration_s / t:.0f}× | {base / t:.2f} |")
    # The same trajectory through both paths: the cost of one Python control call.
    calls = duration_s * 250
    t_cpp, t_py = median_time(rows[1][1], args.repeat), median_time(rows[2][1], args.repeat)
    print(f"\nPython control call beyond a C++ one (same constant law, same trajectory): "
          f"{(t_py - t_cpp) / calls * 1e6:.2f} µs per call")

    # step(): a loop of one-tick calls against one call for the same ticks (same physics).
    ticks = 20000
    hover_sc = slungsim.load_scenario("hover", {"duration_s": 30})

    def one_call():
        slungsim.Simulation(hover_sc).step(ticks)

    def many_calls():
        sim = slungsim.Simulation(hover_sc)
        step = sim.step
        for _ in range(ticks):
            step()

    def empty_calls():
        step = empty.step
        for _ in range(ticks):
            step(0)

    empty = slungsim.Simulation(hover_sc)
    bulk, loop = median_time(one_call, args.repeat), median_time(many_calls, args.repeat)
    call = median_time(empty_calls, args.repeat)
    print(f"Simulation.step(): {loop / ticks * 1e6:.2f} µs per one-tick call against "
          f"{bulk / ticks * 1e6:.2f} µs per tick inside step({ticks}) "
          f"(difference {(loop - bulk) / ticks * 1e6:+.2f} µs); the call alone (step(0)): "
          f"{call / ticks * 1e6:.2f} µs")

    sim = slungsim.Simulation(sc)
    sim.run()
    t_tel = median_time(sim.telemetry, max(args.repeat, 20))
    n = len(sim.telemetry()["t"])
    cols = len(slungsim.telemetry_columns())
    print(f"telemetry() of the 30 s run ({n} rows x {cols} columns): {t_tel * 1e3:.2f} ms "
          f"({t_tel / (n * cols) * 1e9:.1f} ns per value; {t_tel / base:.1%} of the run)")


if __name__ == "__main__":
    main()
