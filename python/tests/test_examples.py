"""The Python examples run as documented (examples/python/), and say what they claim."""

import os
import subprocess
import sys

import pytest

from conftest import REPO

EXAMPLES = REPO / "examples" / "python"


def run(script, *args):
    return subprocess.run([sys.executable, str(EXAMPLES / script), *args], check=True,
                          capture_output=True, text=True, env=os.environ.copy(), timeout=300)


def test_the_pd_example_flies_the_abrupt_stop_three_ways():
    out = run("pd_controller.py").stdout.splitlines()
    rows = [line for line in out if "completed" in line]
    assert len(rows) == 3, out
    assert rows[1].startswith("PD in Python, no alpha feedback")


def test_the_monte_carlo_example_summarises_its_seeds():
    out = run("monte_carlo.py", "--runs", "3").stdout
    assert "3 seeds per world" in out
    assert "abrupt-stop " in out and "abrupt-stop-no-feedback" in out


def test_the_plot_example_writes_a_png(tmp_path):
    pytest.importorskip("matplotlib")
    path = tmp_path / "swing.png"
    run("plot_swing.py", "-o", str(path))
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
