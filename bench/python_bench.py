"""Python bindings: speed of a Python controller against the C++ law, the cost of one
Simulation.step() call, and of telemetry(), all measured in the same run on the same world
(the paper's 30 s abrupt stop, physics 1000 Hz, control 250 Hz); then SlungLoadEnv: its step and
reset against bare Simulation.step() physics of the same world in the same run. Median of
--repeat runs.

    PYTHONPATH=build/python python3 bench/python_bench.py [--repeat 5] [--env-only]
"""

import argparse
import pathlib
import platform
import statistics
import sys
import time

import numpy as np

import slungsim
from slungsim.env import SlungLoadEnv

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


def per_call(loop, calls, repeat):
    """Median seconds per call of `loop(calls)` (which makes `calls` calls)."""
    return median_time(lambda: loop(calls), repeat) / calls


def env_bench(repeat):
    """SlungLoadEnv on the abrupt stop: physics per tick (the env's own Simulation, its held
    hover action, one step(N) call) is the baseline; an env step is one control period of it."""
    steps = 5000  # of 7,500 in an episode: no reset inside a timed loop
    env = SlungLoadEnv("abrupt-stop")
    fast = SlungLoadEnv("abrupt-stop", copy=False)
    env.reset(seed=1)
    sim = env.simulation
    period = sim.scenario.control_period_ticks
    hover = env.hover_action.copy()

    def physics(ticks):
        env.reset(seed=1)
        env.step(hover)  # the held action: hover
        sim.step(ticks)

    def env_steps(e):
        def loop(n):
            e.reset(seed=1)
            step = e.step
            for _ in range(n):
                step(hover)
        return loop

    gain = np.zeros((4, 17))  # a NumPy policy: hover thrust + a PD on the height error
    gain[0, 2], gain[0, 5] = -2.0, -1.0

    def numpy_policy(n):
        obs, _ = env.reset(seed=1)
        step = env.step
        for _ in range(n):
            obs = step(hover + gain @ obs)[0]

    cpp = slungsim.Simulation(slungsim.load_scenario("abrupt-stop"))

    def cpp_law(n):  # the C++ sliding-mode law, advanced one control period per call
        cpp.reset()
        step, observation = cpp.step, cpp.observation
        for _ in range(n):
            step(period)
            observation()

    def resets(seeded):
        def loop(n):
            reset = env.reset
            for k in range(n):
                reset(seed=k) if seeded else reset()
        return loop

    def sim_resets(n):
        reset = sim.reset
        for _ in range(n):
            reset()

    tick = median_time(lambda: physics(steps * period), repeat) / (steps * period)
    rows = [("env.step (copy of the observation: the default)", per_call(env_steps(env), steps, repeat)),
            ("env.step (copy=False: the env's own buffer)", per_call(env_steps(fast), steps, repeat)),
            ("env.step with a NumPy policy (hover + K @ obs)", per_call(numpy_policy, steps, repeat)),
            ("C++ sliding-mode law: Simulation.step(4) + observation()", per_call(cpp_law, steps, repeat))]
    reset_rows = [("env.reset()", per_call(resets(False), 2000, repeat)),
                  ("env.reset(seed=k)", per_call(resets(True), 2000, repeat)),
                  ("Simulation.reset() (the restore alone)", per_call(sim_resets, 2000, repeat))]
    print(f"\nSlungLoadEnv, abrupt-stop, one step = {period} physics ticks; baseline: bare "
          f"Simulation.step() physics {tick * 1e6:.2f} µs/tick, {period * tick * 1e6:.2f} µs per "
          f"{period} ticks (the env's own Simulation, one step({steps * period}) call)")
    print("| what | µs per step | steps/s | × physics of a step | beyond physics |")
    print("|---|---|---|---|---|")
    for label, t in rows:
        print(f"| {label} | {t * 1e6:.2f} | {1 / t / 1e3:.1f} k | {t / (period * tick):.2f} | "
              f"{(t - period * tick) * 1e6:+.2f} µs |")
    print("| what | µs per call | × physics tick |")
    print("|---|---|---|")
    for label, t in reset_rows:
        print(f"| {label} | {t * 1e6:.2f} | {t / tick:.1f} |")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--env-only", action="store_true", help="only the SlungLoadEnv part")
    args = parser.parse_args()
    if args.env_only:
        env_bench(args.repeat)
        return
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
    env_bench(args.repeat)


if __name__ == "__main__":
    main()
