"""load_scenario: the CLI's loader and validation, errors as ScenarioError with file:line:col."""

import os
import pathlib
import resource
import subprocess
import sys
import textwrap

import pytest

import slungsim

WORLDS_DIR = pathlib.Path(__file__).resolve().parents[2] / "worlds"


def test_shipped_worlds_and_controllers_are_listed():
    assert "abrupt-stop" in slungsim.worlds()
    assert "x-frame-hover" in slungsim.worlds()
    assert "long-cable-abrupt-stop" in slungsim.worlds()
    assert sorted(slungsim.worlds()) == sorted(p.stem for p in WORLDS_DIR.glob("*.yaml"))
    assert {"sliding-mode", "pid-cascade", "lqr", "constant"} <= set(slungsim.controllers())


def test_a_world_loads_by_name_with_overrides_applied_as_set(tmp_path):
    sc = slungsim.load_scenario(
        "abrupt-stop", overrides={"payload.mass_kg": 0.2, "duration_s": 5, "seed": 7,
                                  "initial.position_m": [1, 2, 3], "payload.beta_enabled": True})
    assert sc.name == "abrupt-stop"
    assert sc.duration_s == 5.0 and sc.seed == 7
    assert sc.overrides == ["payload.mass_kg=0.2", "duration_s=5", "seed=7",
                            "initial.position_m=[1, 2, 3]", "payload.beta_enabled=true"]
    # the plant the controllers are given follows the override: 0.6 kg vehicle + 0.2 kg mass
    assert sc.plant.total_mass_kg == pytest.approx(0.8, abs=1e-15)
    assert (sc.physics_hz, sc.control_hz, sc.log_hz) == (1000.0, 250.0, 100.0)


def test_a_file_loads_by_path(tmp_path):
    path = tmp_path / "mine.yaml"
    path.write_text("name: mine\nduration_s: 2\n")
    sc = slungsim.load_scenario(path)
    assert sc.name == "mine" and sc.duration_s == 2.0 and sc.source_path == str(path)


def test_a_bad_value_in_a_file_names_file_line_column_and_key(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text("name: bad\npayload:\n  mass_kg: -0.1\n")
    with pytest.raises(slungsim.ScenarioError) as error:
        slungsim.load_scenario(path)
    assert error.value.location == f"{path}:3:12"
    assert error.value.key == "payload.mass_kg"
    assert str(error.value).startswith(f"{path}:3:12: key 'payload.mass_kg'")
    assert isinstance(error.value, ValueError)


def test_an_unknown_key_and_an_unknown_world_get_did_you_mean():
    with pytest.raises(slungsim.ScenarioError, match="did you mean 'mass_kg'"):
        slungsim.load_scenario("hover", overrides={"payload.mas_kg": 0.2})
    with pytest.raises(slungsim.ScenarioError, match="did you mean 'abrupt-stop'"):
        slungsim.load_scenario("abrupt-stp")


def test_an_override_of_an_unsupported_type_is_a_type_error():
    with pytest.raises(TypeError, match="must be a number"):
        slungsim.load_scenario("hover", overrides={"payload.mass_kg": object()})


@pytest.mark.parametrize("overrides", [["payload.mass_kg=0.2"], "payload.mass_kg=0.2",
                                       [("payload.mass_kg", 0.2)]],
                         ids=["list-of-texts", "text", "list-of-pairs"])
def test_overrides_that_are_not_a_mapping_are_a_type_error_naming_the_mapping(overrides):
    with pytest.raises(TypeError, match=r"overrides must be a mapping \{key: value\}.*"
                                        r"\{'payload.mass_kg': 0.2\}.*got a (list|str)"):
        slungsim.load_scenario("hover", overrides=overrides)


def test_an_override_key_that_is_not_a_string_is_a_type_error():
    with pytest.raises(TypeError, match="override key 3 must be a string"):
        slungsim.load_scenario("hover", overrides={3: 0.2})


def test_the_environment_checks_its_overrides_the_same_way():
    from slungsim.env import SlungLoadEnv
    with pytest.raises(TypeError, match="overrides must be a mapping"):
        SlungLoadEnv("hover", overrides=["payload.mass_kg=0.2"])
    env = SlungLoadEnv("hover")
    with pytest.raises(TypeError, match="overrides must be a mapping"):
        env.reset(options={"overrides": ["payload.mass_kg=0.2"]})

def _bounded_child():
    """Hard limits for a child that must reject its input at once (512 MB, 5 s of CPU): yaml-cpp
    0.7 alone allocates until the process dies on a ',' after a complete value."""
    resource.setrlimit(resource.RLIMIT_AS, (512 << 20, 512 << 20))
    resource.setrlimit(resource.RLIMIT_CPU, (5, 5))


@pytest.mark.parametrize(
    "key, value", [("name", '"x",'), ("initial.position_m", "[3,0,0],"), ("name", "&a,")]
)
def test_a_trailing_comma_in_an_override_is_rejected_at_once_with_its_column(key, value):
    # In a child under the limits, so that a regression fails here instead of exhausting memory;
    # the child times only the load (the import of numpy is not the loader's).
    code = textwrap.dedent(
        f"""
        import time, slungsim
        start = time.monotonic()
        try:
            slungsim.load_scenario("hover", overrides={{{key!r}: {value!r}}})
            print("no error")
        except slungsim.ScenarioError as e:
            print(f"{{time.monotonic() - start:.3f}}")
            print(e.location)
            print(e.key)
            print(e)
        """
    )
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
    result = subprocess.run(
        [sys.executable, "-c", code],
        preexec_fn=_bounded_child,
        capture_output=True,
        text=True,
        timeout=60,
        env=env,
    )
    assert result.returncode == 0, result.stderr[-2000:]
    elapsed_s, location, got_key, message = result.stdout.splitlines()[:4]
    assert float(elapsed_s) < 1.0  # milliseconds in fact; 1 s is the bound
    assert location == f"--set {key}={value}"
    assert got_key == key
    column = value.rindex(",") + 1
    assert message.endswith(f"(at 1:{column} of the value)"), message
    assert "value is not valid YAML" in message


def test_a_run_gives_its_resolved_scenario_which_runs_it_again(tmp_path):
    # GIVEN a run with overrides, WHEN its resolved scenario (scenario.yaml of a run folder) is
    # written and run again, THEN the telemetry is the same bits, and the summary names its
    # SHA-256 (checked with hashlib, an independent implementation).
    import hashlib

    import numpy

    first = slungsim.run_scenario("outdoor-sawtooth", {"duration_s": 1, "payload.mass_kg": 0.15})
    text = first.scenario_yaml()
    path = tmp_path / "scenario.yaml"
    path.write_text(text)
    again = slungsim.run_scenario(path)
    for column, values in first.telemetry().items():
        assert numpy.array_equal(values, again.telemetry()[column]), column
    assert first.summary()["scenario_sha256"] == hashlib.sha256(text.encode()).hexdigest()
    assert again.scenario_yaml() == text
