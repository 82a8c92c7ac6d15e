"""slungsim: a quadrotor carrying a slung mass on a hinged rod, simulated with Bullet (double
precision) at C++ speed, with the controllers of Salazar et al. 2024 and your own in Python.

    import slungsim
    scenario = slungsim.load_scenario("abrupt-stop", overrides={"payload.mass_kg": 0.2})
    sim = slungsim.Simulation(scenario)                 # the scenario's C++ controller
    result = sim.run()                                  # status, metrics
    t = sim.telemetry()["t"]                            # NumPy arrays, telemetry.csv's columns

    def hover(observation, reference):                  # a Python controller
        return 0.7 * 9.81, (0.0, 0.0, 0.0)              # (thrust_N, torque_B_Nm)
    sim = slungsim.Simulation(scenario, controller=hover)

A Python controller is called by the same fixed-rate callback as the C++ laws (same control
period, zero-order hold, sensor model, latency and jitter). See README.md, "Python".
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass, field
from typing import Any, Callable, Dict, Mapping, Optional, Union

_packaged_worlds = os.path.join(os.path.dirname(__file__), "worlds")
if os.path.isdir(_packaged_worlds):  # an installed package carries its own copy of worlds/
    os.environ.setdefault("SLUNGSIM_WORLDS_DIR", _packaged_worlds)

from ._core import (  # noqa: E402
    Command,
    Observation,
    PlantModel,
    Reference,
    Scenario,
    ScenarioError,
    State,
    __version__,
    controllers,
    telemetry_columns,
    worlds,
)
from ._core import Simulation as _CoreSimulation  # noqa: E402
from ._core import _load_scenario  # noqa: E402

__all__ = [
    "Command",
    "Observation",
    "PlantModel",
    "Reference",
    "RunResult",
    "Scenario",
    "ScenarioError",
    "Simulation",
    "State",
    "__version__",
    "controllers",
    "load_scenario",
    "telemetry_columns",
    "worlds",
]


def _override_text(value: Any) -> str:
    """The --set text of a Python value (YAML flow syntax)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float)):
        return repr(value)  # shortest round trip; inf/nan are left to the loader's domains
    if isinstance(value, str):
        return value
    if hasattr(value, "tolist"):  # NumPy arrays and scalars
        return _override_text(value.tolist())
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_override_text(v) for v in value) + "]"
    raise TypeError(f"override value {value!r} must be a number, bool, string or a list of them")


def _override_mapping(overrides: Optional[Mapping[str, Any]]) -> Dict[str, Any]:
    """`overrides` as a dict, or TypeError naming the mapping expected (a list of "key=value"
    texts, the CLI's form, is the usual mistake)."""
    if overrides is None:
        return {}
    if not isinstance(overrides, Mapping):
        raise TypeError("overrides must be a mapping {key: value}, e.g. {'payload.mass_kg': 0.2}, "
                        f"got a {type(overrides).__name__}: {overrides!r:.80}")
    for key in overrides:
        if not isinstance(key, str):
            raise TypeError(f"override key {key!r} must be a string like 'payload.mass_kg'")
    return dict(overrides)


def load_scenario(
    name_or_path: Union[str, os.PathLike], overrides: Optional[Mapping[str, Any]] = None
) -> Scenario:
    """Loads a shipped world by name ("abrupt-stop") or a YAML file, with `overrides`
    {"payload.mass_kg": 0.2, ...} applied as the CLI's --set key=value (same loader, same checks).

    Raises ScenarioError (a ValueError) whose message carries file:line:col and the key, and
    TypeError when `overrides` is not a mapping of string keys."""
    texts = [f"{key}={_override_text(value)}" for key, value in _override_mapping(overrides).items()]
    return _load_scenario(os.fspath(name_or_path), texts)


@dataclass(frozen=True)
class RunResult:
    """How a run (so far) ended, with the summary's metrics."""

    status: str  #: completed, diverged, rod_limit_hit, interrupted, controller_error, crashed, running
    message: str
    simulated_time_s: float
    ticks: int
    wall_time_s: float
    real_time_factor: float
    controller_failsafe: int
    metrics: Dict[str, Any] = field(default_factory=dict)

    @property
    def ok(self) -> bool:
        return self.status == "completed"


ControllerLike = Union[None, str, Callable[[Observation, Reference], Any], Any]


class Simulation(_CoreSimulation):
    """One run of `scenario`.

    `controller`: None (the scenario's), a registered name ("sliding-mode", see controllers()),
    a callable `(observation, reference) -> (thrust_N, torque_B_Nm)` or slungsim.Command, or an
    object with `update(observation, reference)` and optionally `reset()` (signatures checked
    here: TypeError). `state()` / `set_state()` / `step()` / `run()` are for between steps, not
    for the controller; `set_state` takes states of the same `fingerprint` only (ValueError)."""

    def __init__(self, scenario: Scenario, controller: ControllerLike = None) -> None:
        super().__init__(scenario, controller)

    def run(self, until_s: Optional[float] = None) -> RunResult:
        """Runs to `until_s` (default: the end). Ctrl-C stops the run as "interrupted" (telemetry
        kept) and raises KeyboardInterrupt."""
        self._run(until_s)
        return self.result()

    def result(self) -> RunResult:
        r = self._result()
        if not self.finished:
            r["status"] = "running"
        summary = self.summary()
        return RunResult(metrics=summary["metrics"], **r)

    def summary(self) -> Dict[str, Any]:
        """The same dict as the CLI's summary.json for this run (so far)."""
        return json.loads(self._summary_json())

    def telemetry_frame(self):
        """telemetry() as a pandas DataFrame (needs pandas)."""
        try:
            import pandas
        except ImportError as error:  # pragma: no cover - depends on the machine
            raise ImportError("telemetry_frame() needs pandas (Debian: python3-pandas)") from error
        return pandas.DataFrame(self.telemetry())


def run_scenario(
    name_or_path: Union[str, os.PathLike],
    overrides: Optional[Mapping[str, Any]] = None,
    controller: ControllerLike = None,
) -> Simulation:
    """load_scenario + Simulation + run, returning the finished Simulation."""
    sim = Simulation(load_scenario(name_or_path, overrides), controller)
    sim.run()
    return sim


__all__.append("run_scenario")
