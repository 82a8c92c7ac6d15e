"""`cmake --install` gives a self-contained package: it imports from site-packages alone (no
PYTHONPATH into the build tree, another working directory) and finds its shipped worlds."""

import os
import pathlib
import subprocess
import sys

import pytest


def test_the_installed_package_imports_and_runs_a_shipped_world(tmp_path):
    build = os.environ.get("SLUNGSIM_BUILD_DIR")
    if not build:
        pytest.skip("SLUNGSIM_BUILD_DIR is not set (ctest sets it)")
    subprocess.run(["cmake", "--install", build, "--prefix", str(tmp_path / "prefix")],
                   check=True, capture_output=True)
    packages = list((tmp_path / "prefix").glob("lib/python3*/dist-packages"))
    assert len(packages) == 1
    package = packages[0] / "slungsim"
    assert (package / "worlds" / "abrupt-stop.yaml").exists()
    assert list(package.glob("_core*.so")) and (package / "_core.pyi").exists()
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "SLUNGSIM_WORLDS_DIR")}
    env["PYTHONPATH"] = str(packages[0])
    code = ("import slungsim, sys; sc = slungsim.load_scenario('hover', {'duration_s': 1}); "
            "print(slungsim.__file__); print(slungsim.Simulation(sc).run().status)")
    out = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=env, check=True,
                         capture_output=True, text=True).stdout.splitlines()
    assert pathlib.Path(out[0]).is_relative_to(packages[0])
    assert out[1] == "completed"
