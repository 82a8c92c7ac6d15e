"""SlungLoadEnv against the Gymnasium API contract, checked by hand (Gymnasium is not a Debian
package here): types and shapes, spaces, seeding determinism, truncation at the duration,
termination on divergence, errors."""

import numpy as np
import pytest

from slungsim.env import SlungLoadEnv


def rollout(env, seed, steps, action_seed=11):
    obs, info = env.reset(seed=seed)
    rng = np.random.default_rng(action_seed)
    trace = [obs]
    rewards = []
    for _ in range(steps):
        action = env.hover_action + rng.normal(0.0, [0.2, 0.002, 0.002, 0.001])
        obs, reward, terminated, truncated, info = env.step(action)
        trace.append(obs)
        rewards.append(reward)
    return np.array(trace), np.array(rewards)


def test_reset_and_step_return_the_gymnasium_types_and_shapes():
    env = SlungLoadEnv("hover", {"duration_s": 1})
    obs, info = env.reset(seed=0)
    assert isinstance(obs, np.ndarray) and obs.dtype == np.float64 and obs.shape == (17,)
    assert env.observation_space.shape == (17,) and env.action_space.shape == (4,)
    assert env.observation_space.contains(obs)
    assert isinstance(info, dict) and info["time_s"] == 0.0
    assert len(env.observation_names) == 17 and len(env.action_names) == 4
    out = env.step(env.hover_action)
    assert len(out) == 5
    obs, reward, terminated, truncated, info = out
    assert obs.shape == (17,) and isinstance(reward, float)
    assert terminated is False and truncated is False
    assert info["time_s"] == pytest.approx(0.004)  # one control period per step
    # action space: thrust in [0, 4 f_max], torques within +-d f_max (d 0.16 m, f_max 4 N)
    # The "+" layout's authority (Table 1: 4 N rotors on 0.16 m arms, k = 0.016 m): 4 x 4 N of
    # collective; roll and pitch one rotor at 4 N on its 0.16 m arm; yaw the two rotors of one
    # spin at 4 N, each reacting with k f.
    np.testing.assert_allclose(env.action_space.low, [0, -0.64, -0.64, -2 * 0.016 * 4])
    np.testing.assert_allclose(env.action_space.high, [16, 0.64, 0.64, 2 * 0.016 * 4])
    a = env.action_space.sample()
    assert env.action_space.contains(a)


def test_the_same_seed_gives_the_same_episode_and_another_seed_another():
    noisy = {"duration_s": 2, "sensors.alpha_noise_rad": 0.01, "input_noise.thrust_variance_N2": 0.1,
             "wind.turbulence.wind20ft_m_s": 5}
    a, ra = rollout(SlungLoadEnv("hover", noisy), seed=3, steps=200)
    b, rb = rollout(SlungLoadEnv("hover", noisy), seed=3, steps=200)
    c, _ = rollout(SlungLoadEnv("hover", noisy), seed=4, steps=200)
    assert a.tobytes() == b.tobytes() and ra.tobytes() == rb.tobytes()
    assert np.max(np.abs(a - c)) > 1e-6
    # seeding also seeds the action space's sampling
    env1, env2 = SlungLoadEnv("hover"), SlungLoadEnv("hover")
    env1.reset(seed=9), env2.reset(seed=9)
    assert env1.action_space.sample().tobytes() == env2.action_space.sample().tobytes()


def test_the_episode_is_truncated_at_the_duration():
    env = SlungLoadEnv("hover", {"duration_s": 0.2})
    env.reset(seed=1)
    flags = [env.step(env.hover_action)[2:4] for _ in range(50)]  # 0.2 s / 4 ms
    assert flags[:-1] == [(False, False)] * 49
    assert flags[-1] == (False, True)
    assert env.simulation.result().status == "completed"
    with pytest.raises(RuntimeError, match="call reset"):
        env.step(env.hover_action)


def test_a_divergence_terminates_the_episode():
    env = SlungLoadEnv("hover", {"duration_s": 5, "limits.max_body_rate_rad_s": 3})
    env.reset(seed=1)
    for _ in range(1250):
        obs, reward, terminated, truncated, info = env.step([10.0, 0.64, 0.0, 0.0])
        if terminated or truncated:
            break
    assert terminated and not truncated and info["status"] == "diverged"
    assert np.all(np.isfinite(obs)) and np.isfinite(reward)


def test_the_reward_is_zero_on_the_reference_and_negative_off_it():
    env = SlungLoadEnv("hover", {"duration_s": 1, "initial.position_m": [2, 0, 5],
                                 "initial.pitch_rad": 0, "initial.alpha_rad": 0})
    env.reset(seed=1)
    _, reward, *_ = env.step(env.hover_action)
    assert reward == pytest.approx(0.0, abs=1e-8)
    env = SlungLoadEnv("hover", {"duration_s": 1})  # starts 3 m off the setpoint, alpha 0.1
    env.reset(seed=1)
    _, reward, *_ = env.step(env.hover_action)
    assert reward < -1.0


def test_a_bad_action_is_refused_and_a_big_one_clipped():
    env = SlungLoadEnv("hover")
    env.reset(seed=1)
    with pytest.raises(ValueError, match="4 finite numbers"):
        env.step([1.0, 0.0])
    with pytest.raises(ValueError, match="4 finite numbers"):
        env.step([np.nan, 0, 0, 0])
    _, _, _, _, info = env.step([100.0, 0, 0, 0])
    assert info["action_clipped"]
    assert env.simulation.telemetry()["thrust"][-1] == 16.0
