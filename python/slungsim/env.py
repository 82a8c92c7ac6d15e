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
"""

from __future__ import annotations

from typing import Any, Dict, Mapping, Optional, Tuple

import numpy as np

from . import Simulation, _override_mapping, load_scenario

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
        self._rng = np.random.default_rng(seed)

    def seed(self, seed: Optional[int] = None):
        self._rng = np.random.default_rng(seed)
        return [seed]

    def sample(self) -> np.ndarray:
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


class _HeldAction:
    """The 'controller' of the environment: returns the agent's action at each control tick."""

    def __init__(self):
        self.action = (0.0, (0.0, 0.0, 0.0))

    def update(self, observation, reference):
        return self.action

    def reset(self):
        pass


class SlungLoadEnv(_EnvBase):
    metadata = {"render_modes": []}
    observation_names = ("ex_m", "ey_m", "ez_m", "evx_m_s", "evy_m_s", "evz_m_s", "qw", "qx",
                         "qy", "qz", "p_rad_s", "q_rad_s", "r_rad_s", "alpha_rad",
                         "alpha_rate_rad_s", "beta_rad", "beta_rate_rad_s")
    action_names = ("thrust_N", "tau_roll_Nm", "tau_pitch_Nm", "tau_yaw_Nm")

    def __init__(self, scenario: str = "abrupt-stop", overrides: Optional[Mapping[str, Any]] = None,
                 swing_weight: float = 1.0):
        self._scenario_name = scenario
        self._overrides = _override_mapping(overrides)
        self.swing_weight = float(swing_weight)
        base = load_scenario(scenario, self._overrides)  # validate now, not at the first reset
        self._default_seed = base.seed
        plant = base.plant
        torque = [float(t) for t in plant.max_torque_B_Nm]  # the layout's authority, per axis
        self.action_space = _box([0.0] + [-t for t in torque], [plant.max_thrust_N] + torque)
        self.observation_space = _box(np.full(17, -np.inf), np.full(17, np.inf))
        self.hover_action = np.array([plant.total_mass_kg * plant.gravity_m_s2, 0.0, 0.0, 0.0])
        self._law = _HeldAction()
        self._sim: Optional[Simulation] = None
        self._period_ticks = base.control_period_ticks
        self._episode = 0
        self.np_random = np.random.default_rng()

    @property
    def simulation(self) -> Simulation:
        """The Simulation of the current episode (telemetry(), summary(), state())."""
        if self._sim is None:
            raise RuntimeError("call reset() first")
        return self._sim

    def _observe(self) -> Tuple[np.ndarray, Dict[str, Any]]:
        o, r = self._sim.observation(), self._sim.reference()
        e_p = o.p_W_m - r.p_W_m
        obs = np.concatenate([e_p, o.v_W_m_s - r.v_W_m_s, o.q_WB_wxyz, o.w_B_rad_s,
                              [o.alpha_rad, o.alpha_rate_rad_s, o.beta_rad, o.beta_rate_rad_s]])
        info = {"time_s": self._sim.time_s, "status": self._sim.result().status
                if self._sim.finished else "running",
                "tracking_error_m": float(np.linalg.norm(e_p)), "alpha_rad": o.alpha_rad,
                "beta_rad": o.beta_rad}
        return obs, info

    def reset(self, *, seed: Optional[int] = None, options: Optional[Mapping[str, Any]] = None):
        """A new episode. `seed` seeds the scenario (noise, turbulence) and the spaces' sampling;
        without it, the first episode uses the scenario's seed and later ones draw seeds from the
        generator of the last seeded reset. options={"overrides": {...}} changes scenario keys
        for this episode."""
        if _gym is not None:  # pragma: no cover
            super().reset(seed=seed)
        elif seed is not None:
            self.np_random = np.random.default_rng(seed)
        if seed is not None:
            scenario_seed = int(seed)
            self.action_space.seed(seed)
        elif self._episode == 0:
            scenario_seed = self._default_seed
        else:
            scenario_seed = int(self.np_random.integers(0, 2**63 - 1))
        self._episode += 1
        overrides = dict(self._overrides)
        overrides.update(_override_mapping((options or {}).get("overrides")))
        overrides["seed"] = scenario_seed
        self._law = _HeldAction()
        self._sim = Simulation(load_scenario(self._scenario_name, overrides), self._law)
        return self._observe()

    def step(self, action):
        if self._sim is None:
            raise RuntimeError("call reset() before step()")
        if self._sim.finished:
            raise RuntimeError("the episode has ended: call reset()")
        a = np.asarray(action, dtype=np.float64).reshape(-1)
        if a.shape != (4,) or not np.all(np.isfinite(a)):
            raise ValueError(f"action must be 4 finite numbers {self.action_names}, got {action!r}")
        clipped = np.clip(a, self.action_space.low, self.action_space.high)
        self._law.action = (float(clipped[0]), clipped[1:])
        self._sim.step(self._period_ticks)
        if not self._sim.finished and self._sim.tick >= self._sim.total_ticks:
            self._sim.step(1)  # the end of the scenario: completes the run (final sample)
        obs, info = self._observe()
        info["action_clipped"] = bool(np.any(clipped != a))
        status = info["status"]
        terminated = status not in ("running", "completed")
        truncated = status == "completed"
        if not np.all(np.isfinite(obs)):  # a diverged state: a finite observation, the worst reward
            obs = np.nan_to_num(obs, nan=0.0, posinf=0.0, neginf=0.0)
        swing = obs[13] ** 2 + obs[15] ** 2
        reward = -(float(np.dot(obs[:3], obs[:3])) + self.swing_weight * float(swing))
        return obs, reward, terminated, truncated, info

    def close(self):
        self._sim = None
