"""Simulation.reset(seed) and SlungLoadEnv.reset(): a restore of the state taken when the
Simulation was built, with the seed's random streams, equals a freshly built Simulation (env) of
that seed bit for bit; it works after a diverged or completed episode; the env keeps its
Simulation (no rebuild) and its step allocates nothing."""

import itertools
import tracemalloc

import numpy as np
import pytest

import slungsim
from slungsim.env import SlungLoadEnv

# Every random stream drawn from: input noise, sensor noise (through the latency pipeline),
# timing jitter and Dryden turbulence (its stationary start is drawn at construction).
NOISY = {"duration_s": 2, "input_noise.thrust_variance_N2": 0.1,
         "input_noise.torque_variance_Nm2": 1e-4, "sensors.alpha_noise_rad": 0.01,
         "sensors.position_noise_m": 0.01, "sensors.latency_control_periods": 2,
         "sensors.jitter_max_ticks": 3, "wind.turbulence.wind20ft_m_s": 6,
         "wind.mean.velocity_m_s": [3, 1, 0], "drag.mass_cd": 0.47,
         "drag.mass_diameter_m": 0.05}


def same_bits(a, b):
    assert list(a) == list(b)
    for name in a:
        assert a[name].tobytes() == b[name].tobytes(), name


def fresh(seed, overrides=NOISY, world="abrupt-stop"):
    return slungsim.Simulation(slungsim.load_scenario(world, {**overrides, "seed": seed}))


@pytest.mark.parametrize("first_seed", [1, 7])  # 7: a reset to the seed it already had
def test_a_seeded_reset_equals_a_fresh_simulation_of_that_seed_bit_for_bit(first_seed):
    sim = fresh(first_seed)
    sim.run(until_s=1.3)  # mid-run: every stream, filter and the latency pipeline advanced
    sim.reset(seed=7)
    assert sim.tick == 0 and sim.seed == 7 and not sim.finished
    assert len(sim.telemetry()["t"]) == 0
    sim.run()
    reference = fresh(7)
    reference.run()
    same_bits(sim.telemetry(), reference.telemetry())
    assert sim.result().metrics == reference.result().metrics
    # A reset without a seed keeps the last one; another seed gives another run.
    sim.reset()
    sim.run()
    same_bits(sim.telemetry(), reference.telemetry())
    sim.reset(seed=8)
    sim.run()
    assert sim.telemetry()["alpha"].tobytes() != reference.telemetry()["alpha"].tobytes()


def test_a_reset_after_a_diverged_run_equals_a_fresh_simulation():
    diverging = {**NOISY, "duration_s": 3, "limits.max_body_rate_rad_s": 0.05}
    sim = fresh(2, diverging)
    sim.run()
    assert sim.result().status == "diverged"
    sim.reset(seed=2)
    sim.run()
    reference = fresh(2, diverging)
    reference.run()
    same_bits(sim.telemetry(), reference.telemetry())
    assert sim.result().status == "diverged" and sim.result().message == reference.result().message


def test_a_python_law_is_reset_as_when_it_is_built():
    calls = []

    class Law:
        def update(self, observation, reference):
            return 7.0, (0.0, 0.0, 0.0)

        def reset(self):
            calls.append("reset")

    sim = slungsim.Simulation(slungsim.load_scenario("hover", {"duration_s": 0.1}), Law())
    assert calls == ["reset"]
    sim.run()
    sim.reset()
    assert calls == ["reset", "reset"] and sim.tick == 0


def rollout(env, seed, steps=None, action_seed=11):
    """The observations, rewards and flags of one episode (to its end unless `steps`)."""
    obs, info = env.reset(seed=seed)
    rng = np.random.default_rng(action_seed)
    trace, rewards, flags = [obs.copy()], [], []
    while steps is None or len(rewards) < steps:
        action = env.hover_action + rng.normal(0.0, [0.5, 0.02, 0.02, 0.004])
        obs, reward, terminated, truncated, info = env.step(action)
        trace.append(obs.copy())
        rewards.append(reward)
        flags.append((terminated, truncated, info["status"]))
        if terminated or truncated:
            break
    return np.array(trace), np.array(rewards), flags


def test_a_seeded_env_reset_equals_a_fresh_env_bit_for_bit():
    env = SlungLoadEnv("abrupt-stop", NOISY)
    rollout(env, seed=1, steps=120)  # an episode left half-way
    sim = env.simulation
    obs, rewards, flags = rollout(env, seed=3)
    assert env.simulation is sim  # restored, not rebuilt
    # Fresh: built with seed 3 (its first episode runs the scenario's seed, the one it was built
    # with, so it does not depend on reseeding).
    built_with_3 = SlungLoadEnv("abrupt-stop", {**NOISY, "seed": 3})
    fresh_obs, fresh_rewards, fresh_flags = rollout(built_with_3, seed=None)
    assert obs.tobytes() == fresh_obs.tobytes() and rewards.tobytes() == fresh_rewards.tobytes()
    assert flags == fresh_flags and flags[-1] == (False, True, "completed")
    # Unseeded resets draw their seeds from the last seeded reset's generator, as a fresh env's.
    a, b = SlungLoadEnv("abrupt-stop", NOISY), SlungLoadEnv("abrupt-stop", NOISY)
    a.reset(seed=5), b.reset(seed=5)
    rollout(a, seed=None, steps=30), rollout(b, seed=None)  # one left half-way, one to its end
    for _ in range(3):
        assert rollout(a, seed=None)[0].tobytes() == rollout(b, seed=None)[0].tobytes()
    assert a.simulation.seed == b.simulation.seed != 5


def test_an_env_reset_after_a_diverged_or_completed_episode_starts_it_again():
    diverging = {"duration_s": 5, "limits.max_body_rate_rad_s": 3}
    env = SlungLoadEnv("hover", diverging)
    env.reset(seed=1)
    for _ in range(1250):
        *_, terminated, truncated, info = env.step([10.0, 0.64, 0.0, 0.0])
        if terminated or truncated:
            break
    assert terminated and info["status"] == "diverged"
    with pytest.raises(RuntimeError, match="call reset"):
        env.step(env.hover_action)
    obs, info = env.reset(seed=1)
    assert info == {"time_s": 0.0, "status": "running", "tracking_error_m": info["tracking_error_m"],
                    "alpha_rad": info["alpha_rad"], "beta_rad": info["beta_rad"]}
    fresh_obs, _ = SlungLoadEnv("hover", {**diverging, "seed": 1}).reset()
    assert obs.tobytes() == fresh_obs.tobytes()
    short = SlungLoadEnv("hover", {"duration_s": 0.2})
    done = rollout(short, seed=4)
    assert done[2][-1] == (False, True, "completed")
    again = rollout(short, seed=4)
    assert done[0].tobytes() == again[0].tobytes() and len(done[1]) == 50  # 0.2 s / 4 ms
    assert len(short.simulation.telemetry()["t"]) == 21  # this episode's rows, 0.2 s at 100 Hz


def test_per_episode_overrides_build_their_own_simulation_and_the_next_reset_goes_back():
    env = SlungLoadEnv("hover", {"duration_s": 1})
    env.reset(seed=1)
    base = env.simulation
    env.reset(seed=1, options={"overrides": {"payload.mass_kg": 0.3}})
    assert env.simulation is not base and env.simulation.scenario.plant.payload_mass_kg == 0.3
    env.reset(seed=1)
    assert env.simulation is base


def test_an_env_step_allocates_nothing():
    """tracemalloc over many steps against over none: a block a step allocated (an array, a list,
    a dict, an Observation), even one freed within the step, would raise the peak above that of
    the measurement alone. With copy=False the step writes the env's own observation and info and
    returns them; what remains (the returned tuple, the reward float) comes from CPython's free
    lists, not the allocator."""
    env = SlungLoadEnv("abrupt-stop", {"duration_s": 30}, copy=False)
    obs, _ = env.reset(seed=1)
    action = env.hover_action.copy()
    step = env.step

    def traced(steps):
        """(memory in use after - before, peak - before) over `steps` steps [bytes]."""
        tracemalloc.start()
        try:
            tracemalloc.reset_peak()
            before, _ = tracemalloc.get_traced_memory()
            for _ in itertools.repeat(None, steps):  # range() would make an int per step
                step(action)
            now, peak = tracemalloc.get_traced_memory()
        finally:
            tracemalloc.stop()
        return now - before, peak - before

    traced(100)  # warm the free lists
    assert traced(3000) == traced(0)
    assert step(action)[0] is obs  # the same buffer, rewritten
    assert "action_clipped" not in env.reset(seed=1)[1]  # a reset's info has no step's key
    # The default copies: a returned observation stays what it was.
    env = SlungLoadEnv("abrupt-stop", {"duration_s": 30})
    first, _ = env.reset(seed=1)
    kept = first.copy()
    env.step(action)
    assert first.tobytes() == kept.tobytes()


MALLOC_COUNTER = r"""
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stddef.h>
unsigned long slungsim_test_allocations = 0;
static void* (*real_malloc)(size_t);
static void* (*real_calloc)(size_t, size_t);
static void* (*real_realloc)(void*, size_t);
void* malloc(size_t n) {
  if (!real_malloc) real_malloc = (void* (*)(size_t))dlsym(RTLD_NEXT, "malloc");
  ++slungsim_test_allocations;
  return real_malloc(n);
}
void* realloc(void* p, size_t n) {
  if (!real_realloc) real_realloc = (void* (*)(void*, size_t))dlsym(RTLD_NEXT, "realloc");
  ++slungsim_test_allocations;
  return real_realloc(p, n);
}
"""

COUNT_STEPS = r"""
import ctypes, itertools, sys
from slungsim.env import SlungLoadEnv
count = ctypes.c_ulong.in_dll(ctypes.CDLL(None), "slungsim_test_allocations")
env = SlungLoadEnv("abrupt-stop", {"duration_s": 30}, copy=sys.argv[1] == "copy")
action = env.hover_action.copy()
env.reset(seed=1)
for _ in range(3000):  # the first episode allocates its telemetry rows, kept for the next
    env.step(action)
env.reset(seed=2)
step = env.step
for _ in range(100):
    step(action)
def calls(steps):
    before = count.value
    for _ in itertools.repeat(None, steps):
        step(action)
    return count.value - before
print(calls(0), calls(2000))
"""


def test_an_env_step_calls_malloc_nowhere(tmp_path):
    """The C heap too (the engine, pybind11, NumPy): malloc and realloc counted by a preloaded
    counter over 2,000 steps of a second episode (control ticks, logged rows, the observation and
    the returned values), against the count over none."""
    import os
    import shutil
    import subprocess
    import sys

    cc = shutil.which("cc") or shutil.which("gcc")
    if cc is None:
        pytest.skip("no C compiler for the malloc counter")
    source = tmp_path / "count.c"
    source.write_text(MALLOC_COUNTER)
    library = tmp_path / "libcount.so"
    subprocess.run([cc, "-O2", "-shared", "-fPIC", str(source), "-o", str(library), "-ldl"],
                   check=True)
    for mode in ("copy", "no-copy"):
        out = subprocess.run([sys.executable, "-c", COUNT_STEPS, mode], check=True,
                             capture_output=True, text=True,
                             env={**os.environ, "LD_PRELOAD": str(library)}).stdout
        over_none, over_steps = map(int, out.split())
        assert over_steps == over_none == 0, (mode, out)
