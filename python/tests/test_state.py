"""state() / set_state(): bit-identical continuation, also with noise and turbulence on; the
telemetry keeps the rows before the restored tick."""

import copy

import numpy as np

import slungsim

EVERYTHING = {"duration_s": 6, "input_noise.thrust_variance_N2": 0.1,
              "sensors.alpha_noise_rad": 0.01, "sensors.latency_control_periods": 2,
              "sensors.jitter_max_ticks": 3, "wind.turbulence.wind20ft_m_s": 6,
              "wind.mean.velocity_m_s": [3, 1, 0], "drag.mass_cd": 0.47,
              "drag.mass_diameter_m": 0.05}


def same_bits(a, b):
    assert list(a) == list(b)
    for name in a:
        assert a[name].tobytes() == b[name].tobytes(), name


def test_set_state_into_a_fresh_simulation_continues_bit_for_bit():
    sc = slungsim.load_scenario("abrupt-stop", EVERYTHING)
    original = slungsim.Simulation(sc)
    original.step(2345)
    snapshot = original.state()
    assert snapshot.tick == 2345 and snapshot.has_controller_state
    original.run()
    fresh = slungsim.Simulation(sc)
    fresh.set_state(copy.deepcopy(snapshot))
    fresh.run()
    tail = {k: v[original.telemetry()["t"] >= 2.345] for k, v in original.telemetry().items()}
    same_bits(tail, fresh.telemetry())
    assert original.summary()["metrics"]["final_position_m"] == \
        fresh.summary()["metrics"]["final_position_m"]


def test_rewinding_gives_the_same_future_and_truncates_the_telemetry():
    sc = slungsim.load_scenario("abrupt-stop", EVERYTHING)
    sim = slungsim.Simulation(sc)
    sim.run(until_s=2.0)
    at2 = sim.state()
    sim.run()
    first = sim.telemetry()
    sim.set_state(at2)
    assert sim.time_s == 2.0 and not sim.finished
    assert sim.telemetry()["t"][-1] < 2.0  # the rows from 2 s on belong to the old future
    sim.run()
    same_bits(first, sim.telemetry())


def test_a_state_from_another_setup_is_refused():
    planar = slungsim.Simulation(slungsim.load_scenario("hover"))
    gimbal = slungsim.Simulation(slungsim.load_scenario("hover", {"payload.beta_enabled": True}))
    try:
        planar.set_state(gimbal.state())
    except ValueError as error:
        assert "joint" in str(error)
    else:
        raise AssertionError("a two-joint state went into a one-joint model")


def test_a_python_law_keeps_its_own_state_across_set_state():
    class Integrating:
        def __init__(self):
            self.calls = 0

        def update(self, o, r):
            self.calls += 1
            return 0.7 * 9.81, (0, 0, 0)

    law = Integrating()
    sim = slungsim.Simulation(slungsim.load_scenario("hover", {"duration_s": 1}), law)
    sim.run(until_s=0.5)
    s = sim.state()
    assert not s.has_controller_state
    sim.run()
    sim.set_state(s)
    sim.run()
    assert law.calls == 125 + 125 + 125  # not rewound: it is the caller's object
    np.testing.assert_allclose(sim.telemetry()["t"][-1], 1.0)
