"""Simulation with the scenario's C++ law: telemetry and summary equal the CLI's files for the
same run, stepping and run(until_s) agree, the GIL is released while C++ steps."""

import _thread
import json
import subprocess
import sys
import threading

import numpy as np
import pytest

import slungsim

NONDETERMINISTIC = {"wall_time_s", "real_time_factor"}


def test_telemetry_and_summary_equal_the_cli_files_for_the_same_run(cli, tmp_path):
    overrides = {"duration_s": 8, "sensors.alpha_noise_rad": 0.01, "wind.mean.velocity_m_s": [2, 0, 0]}
    subprocess.run([cli, "run", "abrupt-stop", "--out", str(tmp_path)]
                   + [a for k, v in overrides.items()
                      for a in ("--set", f"{k}={slungsim._override_text(v)}")],
                   check=True, capture_output=True)
    sim = slungsim.Simulation(slungsim.load_scenario("abrupt-stop", overrides))
    result = sim.run()
    assert result.status == "completed"

    with open(tmp_path / "telemetry.csv") as f:
        header = f.readline().strip().split(",")
    csv = np.loadtxt(tmp_path / "telemetry.csv", delimiter=",", skiprows=1)
    telemetry = sim.telemetry()
    assert list(telemetry) == header  # exactly the CSV's columns, in order
    assert [c[0] for c in slungsim.telemetry_columns()] == header
    for i, name in enumerate(header):
        # shortest round-trip text: the values are the same doubles (-0 is written as 0)
        np.testing.assert_array_equal(telemetry[name], csv[:, i], err_msg=name)

    cli_summary = json.loads((tmp_path / "summary.json").read_text())
    summary = sim.summary()
    for key in NONDETERMINISTIC:
        cli_summary.pop(key), summary.pop(key)
    assert summary == cli_summary
    assert result.metrics == cli_summary["metrics"]


def test_the_frame_has_the_telemetry_columns():
    pandas = pytest.importorskip("pandas")
    sim = slungsim.Simulation(slungsim.load_scenario("hover", {"duration_s": 1}))
    sim.run()
    frame = sim.telemetry_frame()
    assert isinstance(frame, pandas.DataFrame)
    assert list(frame.columns) == [c[0] for c in slungsim.telemetry_columns()]
    assert len(frame) == 101


def test_stepping_by_ticks_and_run_until_give_the_same_trajectory():
    sc = slungsim.load_scenario("forward", {"duration_s": 3})
    a = slungsim.Simulation(sc)
    while a.step(7):
        pass
    b = slungsim.Simulation(sc)
    b.run(until_s=1.234)
    assert b.time_s == pytest.approx(1.234, abs=1e-12) and not b.finished
    assert b.result().status == "running"
    b.run()
    assert a.finished and b.finished and a.tick == b.tick == 3000
    for name, values in a.telemetry().items():
        np.testing.assert_array_equal(values, b.telemetry()[name], err_msg=name)


def test_observation_and_reference_are_the_true_state_now():
    sim = slungsim.Simulation(slungsim.load_scenario("abrupt-stop"))
    o = sim.observation()
    # paper Table 1 initial state: x = 3, z = 0, theta = 0.1, alpha = 0.1
    np.testing.assert_allclose(o.p_W_m, [3.0, 0.0, 0.0], atol=1e-15)
    assert o.alpha_rad == pytest.approx(0.1, abs=1e-15)
    q = o.q_WB_wxyz
    assert q == pytest.approx([np.cos(0.05), 0.0, np.sin(0.05), 0.0], abs=1e-15)
    np.testing.assert_allclose(sim.reference().p_W_m, [2.0, 0.0, 5.0])
    assert sim.plant.total_mass_kg == pytest.approx(0.7)


def watcher_during(work, interrupt):
    """Runs `work()` while a second thread waits to run Python; returns what the watcher saw of
    `inside` (None if it never ran) and whether `work` ended by KeyboardInterrupt.

    With a switch interval far longer than the test, CPython never takes the GIL from a running
    thread: the watcher, woken before `work` starts, runs only once this thread gives the GIL up
    by itself (C++ code releasing it, or the join after `work`). So what the watcher sees depends
    on `work`, not on the scheduler. With `interrupt`, a watcher that ran inside `work` then
    raises KeyboardInterrupt in this thread (Ctrl-C): a `work` that releases the GIL is
    interrupted by it, so the test waits for that event instead of for a time."""
    inside = [False]
    seen = []
    go = threading.Event()

    def watch():
        go.wait()
        seen.append(inside[0])
        if interrupt and seen[0]:
            _thread.interrupt_main()

    watcher = threading.Thread(target=watch)
    interval = sys.getswitchinterval()
    sys.setswitchinterval(1000.0)
    interrupted = False
    try:
        watcher.start()
        inside[0] = True
        go.set()
        try:
            work()
        except KeyboardInterrupt:
            interrupted = True
        inside[0] = False
        watcher.join()
    finally:
        sys.setswitchinterval(interval)
    return (seen[0] if seen else None), interrupted


# Hover thrust, level start: the vehicle stays put however long the run (no divergence). One
# control tick per 1000 physics ticks: C++ steps 1000 ticks between two takes of the GIL. If
# the GIL were held, the watcher could not interrupt and the 3000 s run would complete.
STILL = {"duration_s": 3000, "rates.control_hz": 1, "initial.pitch_rad": 0, "initial.alpha_rad": 0}


def test_the_gil_is_released_while_cpp_steps():
    sim = slungsim.Simulation(slungsim.load_scenario("hover", STILL), "constant")
    seen, interrupted = watcher_during(lambda: sim.run(), interrupt=True)
    assert seen is True and interrupted
    assert sim.result().status == "interrupted" and 0 < sim.tick < sim.total_ticks
    # and the check can fail: C code that keeps the GIL (a sum over a range) is not seen
    assert watcher_during(lambda: sum(range(2_000_000)), interrupt=False) == (False, False)


def test_the_gil_is_released_between_the_calls_of_a_python_law():
    calls = []

    def law(o, r):
        calls.append(o.t_s)
        return 0.7 * 9.81, (0.0, 0.0, 0.0)

    sim = slungsim.Simulation(slungsim.load_scenario("hover", STILL), law)
    seen, interrupted = watcher_during(lambda: sim.run(), interrupt=True)
    assert seen is True and interrupted and sim.result().status == "interrupted"
    # every control tick before the interruption called the law: ticks 0, 1000, ... < tick. The
    # Ctrl-C may land inside the last call (raised by the first Python line of the law, before it
    # records the call), so that one may be missing; none other.
    control_ticks = -(-sim.tick // 1000)
    assert control_ticks - 1 <= len(calls) <= control_ticks
    assert calls == [k * 1.0 for k in range(len(calls))]
