"""A Gymnasium-style environment: fly the slung load with your own policy, one control period per
step, through the same fixed-rate callback as every controller.

    from slungsim.env import SlungLoadEnv
    env = SlungLoadEnv("abrupt-stop")
    obs, info = env.reset(seed=1)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())

It subclasses gymnasium.Env when gymnasium is importable and stands alone otherwise (same
methods, spaces as slungsim.env.Box with low/high/shape/dtype/sample/contains).

Observation (float64, 17; names in `observation_names`): position error p - p_ref [m] (3),
velocity error v - v_ref [m/s] (3), attitude quaternion (w, x, y, z) (4), body rates [rad/s] (3),
alpha, alpha_dot, beta, beta_dot [rad, rad/s]. It is the true state: sensor noise and latency
(scenario `sensors`) apply to controllers passed to Simulation, not to this observation; input
noise and timing jitter do apply to the action.

Action (float64, 4): collective thrust [N] in [0, 4 f_max] and body torques (roll, pitch, yaw)
[N m] in [-d f_max, d f_max] (d = arm length, f_max = max rotor thrust); clipped to these bounds
(info["action_clipped"]). It is held for one control period (zero-order hold).

Reward: -(|p - p_ref|^2 + swing_weight (alpha^2 + beta^2)) per step. terminated: the run
diverged, hit the rod stop (with alpha_limit.fatal) or the physics failed; truncated: the
scenario's duration was reached.

Speed: the env builds its Simulation once (at the first reset). reset() restores the state taken
then, with the random streams of the episode's seed (Simulation.reset): bit for bit the episode a
freshly built env of that seed runs, without rebuilding the Bullet world. The action is held by a
C++ law (no Python call inside the physics) and a step runs its control period in C++ with the
GIL released, writing the observation into the env's own buffer. step() returns a copy of it
(copy=True, the default) or, with copy=False, the buffer itself and the env's own info dict,
both rewritten by the next step: then a step allocates nothing.
"""

from __future__ import annotations

from typing import Any, Dict, Mapping, Optional, Tuple

import numpy as np

from . import Simulation, _override_mapping, load_scenario
from ._core import HeldAction

try:  # pragma: no cover - depends on the machine
    import gymnasium as _gym

    _EnvBase = _gym.Env
    _Box = _gym.spaces.Box
except ImportError:  # Gymnasium is not a Debian package: stand alone
    _gym = None
    _EnvBase = object
    _Box = None


class Box:
    """A box in R^n (the part of gymnasium.spaces.Box that an agent uses)."""

    def __init__(self, low, high, dtype=np.float64, seed: Optional[int] = None):
        self.low = np.asarray(low, dtype=dtype)
        self.high = np.asarray(high, dtype=dtype)
        if self.low.shape != self.high.shape:
            raise ValueError("low and high must have the same shape")
        self.shape = self.low.shape
        self.dtype = np.dtype(dtype)
        self.seed(seed)

    def seed(self, seed: Optional[int] = None):
        # The generator is made at the first sample (default_rng costs ~10 us: a seeded reset
        # would pay it every episode); it starts from `seed` whenever it is made.
        self._seed, self._rng = seed, None
        return [seed]

    def sample(self) -> np.ndarray:
        if self._rng is None:
            self._rng = np.random.default_rng(self._seed)
        low = np.where(np.isfinite(self.low), self.low, -1.0)
        high = np.where(np.isfinite(self.high), self.high, 1.0)
        return self._rng.uniform(low, high).astype(self.dtype)

    def contains(self, x) -> bool:
        x = np.asarray(x)
        return (x.shape == self.shape and np.can_cast(x.dtype, self.dtype)
                and bool(np.all(x >= self.low)) and bool(np.all(x <= self.high)))

    __contains__ = contains

    def __repr__(self) -> str:
        return f"Box({self.low}, {self.high}, {self.shape}, {self.dtype})"


def _box(low, high):
    if _Box is not None:  # pragma: no cover
        return _Box(low=np.asarray(low, np.float64), high=np.asarray(high, np.float64),
                    dtype=np.float64)
    return Box(low, high)


class SlungLoadEnv(_EnvBase):
    metadata = {"render_modes": []}
    observation_names = ("ex_m", "ey_m", "ez_m", "evx_m_s", "evy_m_s", "evz_m_s", "qw", "qx",
                         "qy", "qz", "p_rad_s", "q_rad_s", "r_rad_s", "alpha_rad",
                         "alpha_rate_rad_s", "beta_rad", "beta_rate_rad_s")
    action_names = ("thrust_N", "tau_roll_Nm", "tau_pitch_Nm", "tau_yaw_Nm")

    def __init__(self, scenario: str = "abrupt-stop", overrides: Optional[Mapping[str, Any]] = None,
                 swing_weight: float = 1.0, copy: bool = True):
        self._scenario_name = scenario
        self._overrides = _override_mapping(overrides)
        self.swing_weight = float(swing_weight)
        self.copy = bool(copy)
        base = load_scenario(scenario, self._overrides)  # validate now, not at the first reset
        self._base_scenario = base
        self._default_seed = base.seed
        plant = base.plant
        torque = [float(t) for t in plant.max_torque_B_Nm]  # the layout's authority, per axis
        self.action_space = _box([0.0] + [-t for t in torque], [plant.max_thrust_N] + torque)
        self.observation_space = _box(np.full(17, -np.inf), np.full(17, np.inf))
        self.hover_action = np.array([plant.total_mass_kg * plant.gravity_m_s2, 0.0, 0.0, 0.0])
        self._held = HeldAction(self.action_space.low, self.action_space.high)
        self._base_sim: Optional[Simulation] = None  # built at the first reset, then restored
        self._sim: Optional[Simulation] = None
        self._env_step = None
        self._obs = np.zeros(17)  # written in place by every step (returned as is with copy=False)
        self._info: Dict[str, Any] = {}
        self._episode = 0
        self._np_random_seed: Optional[int] = None
        self._np_random: Optional[np.random.Generator] = None

    if _gym is None:
        @property
        def np_random(self) -> np.random.Generator:
            """The env's generator (Gymnasium's np_random), made at its first use from the last
            reset's seed (so a seeded reset does not pay for a generator it may never use)."""
            if self._np_random is None:
                self._np_random = np.random.default_rng(self._np_random_seed)
            return self._np_random

        @np_random.setter
        def np_random(self, value: np.random.Generator) -> None:
            self._np_random = value

    @property
    def simulation(self) -> Simulation:
        """The Simulation of the current episode (telemetry(), summary(), state()). The same
        object across episodes without per-episode overrides: reset() rewinds it."""
        if self._sim is None:
            raise RuntimeError("call reset() first")
        return self._sim

    def _info_of(self, status, error_m, alpha_rad, beta_rad, time_s) -> Dict[str, Any]:
        info = {} if self.copy else self._info
        info["time_s"] = time_s
        info["status"] = "running" if status == 0 else self._sim._result()["status"]
        info["tracking_error_m"] = error_m
        info["alpha_rad"] = alpha_rad
        info["beta_rad"] = beta_rad
        return info

    def reset(self, *, seed: Optional[int] = None, options: Optional[Mapping[str, Any]] = None):
        """A new episode. `seed` seeds the scenario (noise, turbulence) and the spaces' sampling;
        without it, the first episode uses the scenario's seed and later ones draw seeds from the
        generator of the last seeded reset. options={"overrides": {...}} changes scenario keys
        for this episode (that episode builds its own Simulation; the others restore one: the
        state taken when it was built, with the seed's random streams, bit for bit as a freshly
        built one)."""
        if _gym is not None:  # pragma: no cover
            super().reset(seed=seed)
        elif seed is not None:
            self._np_random_seed, self._np_random = int(seed), None
        if seed is not None:
            scenario_seed = int(seed)
            self.action_space.seed(seed)
        elif self._episode == 0:
            scenario_seed = self._default_seed
        else:
            scenario_seed = int(self.np_random.integers(0, 2**63 - 1))
        self._episode += 1
        episode_overrides = _override_mapping((options or {}).get("overrides"))
        if episode_overrides:
            overrides = dict(self._overrides)
            overrides.update(episode_overrides)
            overrides["seed"] = scenario_seed
            self._sim = Simulation(load_scenario(self._scenario_name, overrides), self._held)
        else:
            if self._base_sim is None:
                self._base_sim = Simulation(self._base_scenario, self._held)
            self._sim = self._base_sim
            self._sim.reset(scenario_seed)
        # Bound once per episode: a step then makes no attribute lookup through the Simulation.
        self._env_step = self._sim._env_step
        _, _, _, error_m, alpha_rad, beta_rad, time_s = self._sim._env_observation(self._obs)
        obs = self._obs.copy() if self.copy else self._obs
        info = self._info_of(0, error_m, alpha_rad, beta_rad, time_s)
        info.pop("action_clipped", None)  # the env's own dict (copy=False) had the last step's
        return obs, info

    def step(self, action):
        """One control period with `action` held. With copy=False the observation and the info
        dict are the env's own, rewritten by the next step (nothing is allocated per step)."""
        if self._sim is None:
            raise RuntimeError("call reset() before step()")
        status, clipped, reward, error_m, alpha_rad, beta_rad, time_s = self._env_step(
            action, self.swing_weight, self._obs)
        if status == 3:
            raise ValueError(f"action must be 4 finite numbers {self.action_names}, got {action!r}")
        info = self._info_of(status, error_m, alpha_rad, beta_rad, time_s)
        info["action_clipped"] = clipped
        obs = self._obs.copy() if self.copy else self._obs
        return obs, reward, status == 2, status == 1, info

    def close(self):
        self._sim = self._env_step = None
        self._base_sim = None
