"""The Python examples run as documented (examples/python/) and show what their docstrings and the
README say they show. The numbers they print are recomputed here from the telemetry with NumPy
(not from the engine's metrics code), and their qualitative claims (alpha feedback damps the
swing, each seed its own noise, the plot is the telemetry) are checked."""

import importlib.util
import math
import os
import runpy
import struct
import subprocess
import sys

import numpy as np
import pytest

import slungsim
from conftest import REPO

EXAMPLES = REPO / "examples" / "python"
SETTLE_THRESHOLD_RAD = 0.05  # README / summary.json: |alpha| below 0.05 rad ...
SETTLE_DWELL_S = 1.0         # ... for good: still below at least 1 s later, to the end


def run(script, *args):
    return subprocess.run([sys.executable, str(EXAMPLES / script), *args], check=True,
                          capture_output=True, text=True, env=os.environ.copy(), timeout=300)


def example_module(script):
    spec = importlib.util.spec_from_file_location(script[:-3], EXAMPLES / script)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def swing_numbers(telemetry):
    """(peak, rms, settling time) of alpha from the logged samples, by their definitions: the
    largest |alpha|, the RMS over the samples, the time from the start after which |alpha| stays
    below the threshold (inf if it is not below for at least the dwell by the end)."""
    t, alpha = telemetry["t"], np.abs(telemetry["alpha"])
    above = np.flatnonzero(alpha >= SETTLE_THRESHOLD_RAD)
    if above.size == 0:
        settle = 0.0
    elif t[-1] - t[above[-1]] < SETTLE_DWELL_S:
        settle = math.inf
    else:
        settle = t[above[-1]] - t[0]
    return alpha.max(), math.sqrt(np.mean(alpha ** 2)), settle


# pd_controller.py --------------------------------------------------------------------------


def pd_table(stdout):
    """{label: (status, peak, rms, settles)} of the example's table (labels are 38 wide)."""
    rows = {}
    for line in stdout.splitlines()[1:]:
        label, rest = line[:38].strip(), line[38:].split()
        # completed  0.973 rad  0.124 rad  18.06 s  94x real time
        rows[label] = (rest[0], float(rest[1]), float(rest[3]), float(rest[5]))
    return rows


def test_the_pd_example_flies_the_abrupt_stop_three_ways_and_prints_what_the_telemetry_says():
    rows = pd_table(run("pd_controller.py").stdout)
    labels = ["sliding-mode (C++, the paper's)", "PD in Python, no alpha feedback",
              "PD in Python, alpha feedback 1 m/s/rad"]
    assert list(rows) == labels
    example = example_module("pd_controller.py")
    scenario = slungsim.load_scenario("abrupt-stop")
    laws = ["sliding-mode", example.CascadedPD(scenario.plant, 0.0),
            example.CascadedPD(scenario.plant, 1.0)]
    for label, law in zip(labels, laws):
        sim = slungsim.Simulation(scenario, law)
        assert sim.run().status == "completed"
        status, peak, rms, settles = rows[label]
        assert status == "completed"
        want_peak, want_rms, want_settle = swing_numbers(sim.telemetry())
        # printed with 3 (2 for the time) decimals: half a unit of the last digit, plus the
        # binary-to-decimal rounding of a number of order 1 (1e-15)
        assert peak == pytest.approx(want_peak, abs=5e-4 + 1e-15), label
        assert rms == pytest.approx(want_rms, abs=5e-4 + 1e-15), label
        assert settles == pytest.approx(want_settle, abs=5e-3 + 1e-15), label
    # The point of the example: feeding alpha into the trajectory damps the PD's swing. Without
    # it the swing never settles in the 30 s; with it, it does and its RMS drops by a third.
    _, _, rms_without, settle_without = rows[labels[1]]
    _, _, rms_with, settle_with = rows[labels[2]]
    assert settle_without == math.inf and settle_with < 30.0
    assert rms_with < 0.75 * rms_without


def test_the_pd_example_runs_through_the_fixed_rate_callback():
    # "through the same fixed-rate callback as the C++ laws": one call per control period, at
    # t = k / 250 s, and nowhere else.
    example = example_module("pd_controller.py")
    scenario = slungsim.load_scenario("abrupt-stop", {"duration_s": 2})
    law = example.CascadedPD(scenario.plant, 1.0)
    times = []
    update = law.update

    def counted(o, r):
        times.append(o.t_s)
        return update(o, r)

    law.update = counted
    slungsim.Simulation(scenario, law).run()
    assert len(times) == 500
    np.testing.assert_allclose(times, np.arange(500) * 0.004, rtol=0, atol=1e-12)


# monte_carlo.py -----------------------------------------------------------------------------


def monte_carlo_rows(stdout):
    """{world: {peak_mean, peak_sd, p5, p95, rms_mean, rms_sd, settled, median}}."""
    rows = {}
    for line in stdout.splitlines()[1:]:
        world, rest = line[:24].strip(), line[24:].replace("|", " ").replace("[", " ")
        words = rest.replace("]", " ").replace(",", " ").split()
        # peak M ± S P5 P95 rms M ± S settled in F% of runs median X s  Nx real time
        row = {"peak_mean": float(words[1]), "peak_sd": float(words[3]), "p5": float(words[4]),
               "p95": float(words[5]), "rms_mean": float(words[7]), "rms_sd": float(words[9]),
               "settled": float(words[12].rstrip("%")) / 100}
        row["median"] = float(words[16]) if "median" in words else None
        rows[world] = row
    return rows


def test_the_monte_carlo_example_prints_the_statistics_of_its_seeds():
    runs = 4
    out = run("monte_carlo.py", "--runs", str(runs)).stdout
    assert out.splitlines()[0].startswith(f"{runs} seeds per world")
    rows = monte_carlo_rows(out)
    assert list(rows) == ["abrupt-stop", "abrupt-stop-no-feedback"]
    realism = example_module("monte_carlo.py").REALISM
    for world, row in rows.items():
        peaks, rms, settle, wind = [], [], [], []
        for seed in range(1, runs + 1):  # "each run its own seed": seeds 1..N
            sim = slungsim.Simulation(slungsim.load_scenario(world, {**realism, "seed": seed}))
            sim.run()
            p, r, s = swing_numbers(sim.telemetry())
            peaks.append(p), rms.append(r), settle.append(s)
            wind.append(sim.telemetry()["wind_x"])
        peaks, rms, settle = map(np.array, (peaks, rms, settle))
        half = 5e-4 + 1e-15  # half a unit of the 3rd decimal, plus decimal rounding
        assert row["peak_mean"] == pytest.approx(peaks.mean(), abs=half), world
        assert row["peak_sd"] == pytest.approx(peaks.std(ddof=1), abs=half), world
        p5, p95 = np.percentile(peaks, [5, 95])
        assert (row["p5"], row["p95"]) == pytest.approx((p5, p95), abs=half), world
        assert row["rms_mean"] == pytest.approx(rms.mean(), abs=half), world
        assert row["rms_sd"] == pytest.approx(rms.std(ddof=1), abs=half), world
        settled = np.isfinite(settle)
        assert row["settled"] == pytest.approx(settled.mean(), abs=5e-3), world
        if settled.any():
            assert row["median"] == pytest.approx(np.median(settle[settled]), abs=0.05), world
        else:
            assert row["median"] is None
        # its own noise and gusts per seed: no two runs fly the same turbulence or swing
        assert len({w.tobytes() for w in wind}) == runs and np.ptp(wind[0]) > 0
        assert len(set(peaks.tolist())) == runs
    # with alpha feedback the swing is smaller and settles; without it, it does not
    fb, nofb = rows["abrupt-stop"], rows["abrupt-stop-no-feedback"]
    assert fb["peak_mean"] < nofb["peak_mean"] and fb["rms_mean"] < nofb["rms_mean"]
    assert fb["settled"] == 1.0 and nofb["settled"] == 0.0


# plot_swing.py ------------------------------------------------------------------------------


def test_the_plot_example_writes_a_png(tmp_path):
    pytest.importorskip("matplotlib")
    path = tmp_path / "swing.png"
    run("plot_swing.py", "-o", str(path))
    png = path.read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    width, height = struct.unpack(">II", png[16:24])  # IHDR
    assert (width, height) == (960, 660)  # figsize 8 x 5.5 in at 120 dpi


def test_the_plot_shows_the_telemetry_of_both_worlds(tmp_path, monkeypatch):
    matplotlib = pytest.importorskip("matplotlib")
    matplotlib.use("Agg")
    import matplotlib.figure

    saved = []
    monkeypatch.setattr(matplotlib.figure.Figure, "savefig",
                        lambda figure, *args, **kwargs: saved.append(figure))
    monkeypatch.setattr(sys, "argv", ["plot_swing.py", "-o", str(tmp_path / "unused.png")])
    with pytest.raises(SystemExit) as exit_code:
        runpy.run_path(str(EXAMPLES / "plot_swing.py"), run_name="__main__")
    assert exit_code.value.code == 0 and len(saved) == 1
    ax_v, ax_alpha = saved[0].axes
    lines_v = {line.get_label(): line for line in ax_v.get_lines()}
    lines_alpha = {line.get_label(): line for line in ax_alpha.get_lines()}
    assert list(lines_v) == ["with α feedback", "without α feedback", "reference"]
    telemetry = {}
    for world, label in (("abrupt-stop", "with α feedback"),
                         ("abrupt-stop-no-feedback", "without α feedback")):
        t = slungsim.run_scenario(world).telemetry()
        telemetry[label] = t
        # the curves are the telemetry, sample for sample
        np.testing.assert_array_equal(lines_v[label].get_xdata(), t["t"])
        np.testing.assert_array_equal(lines_v[label].get_ydata(), t["vx"])
        np.testing.assert_array_equal(lines_alpha[label].get_ydata(), t["alpha"])
    # the rod's stop at +-pi/4 is drawn
    limits = sorted(line.get_ydata()[0] for label, line in lines_alpha.items()
                    if label not in telemetry)
    assert limits == [-math.pi / 4, math.pi / 4]
    # the title's claim: the reference stops abruptly at t = 15 s (8 m/s to 0 in one sample)
    t, v_ref = lines_v["reference"].get_xdata(), lines_v["reference"].get_ydata()
    assert ax_v.get_title() == "Abrupt stop at t = 15 s (Salazar et al. 2024, Fig. 4)"
    assert v_ref[t < 15.0][-1] == pytest.approx(8.0, abs=0.02) and np.all(v_ref[t >= 15.0] == 0)
    # and what it shows: after the stop the swing with feedback is the smaller one
    after = t >= 15.0
    rms = {label: np.sqrt(np.mean(tel["alpha"][after] ** 2)) for label, tel in telemetry.items()}
    assert rms["with α feedback"] < 0.5 * rms["without α feedback"]
