"""Simulation with the scenario's C++ law: telemetry and summary equal the CLI's files for the
same run, stepping and run(until_s) agree, the GIL is released while C++ steps."""

import json
import subprocess
import threading
import time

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


def test_the_gil_is_released_while_cpp_steps():
    sim = slungsim.Simulation(slungsim.load_scenario("hover", {"duration_s": 2000}))
    ticks_seen = []
    done = threading.Event()

    def watcher():
        while not done.is_set():
            ticks_seen.append(1)
            time.sleep(0.001)

    thread = threading.Thread(target=watcher)
    thread.start()
    start = time.perf_counter()
    sim.run(until_s=400)
    elapsed = time.perf_counter() - start
    done.set()
    thread.join()
    # the other Python thread ran throughout (a held GIL would starve it to ~1 switch / 5 ms)
    assert elapsed > 0.2
    assert len(ticks_seen) > 0.3 * elapsed / 0.001
