"""A Python controller goes through the same fixed-rate callback as the C++ laws: a Python
re-implementation of the sliding-mode law matches the C++ law's telemetry to 1e-9 (with and
without sensor noise, latency and jitter). Errors across the boundary: exceptions, bad return
values, Ctrl-C."""

import _thread
import threading

import numpy as np
import pytest

import slungsim
from sliding_mode_law import SlidingModeLaw

REALISM = {"sensors.alpha_noise_rad": 0.01, "sensors.position_noise_m": 0.02,
           "sensors.latency_control_periods": 2, "sensors.jitter_max_ticks": 3,
           "input_noise.thrust_variance_N2": 0.1}


@pytest.mark.parametrize("overrides", [{}, REALISM], ids=["ideal", "noise-latency-jitter"])
def test_python_sliding_mode_matches_the_cpp_law_to_1e_9(overrides):
    sc = slungsim.load_scenario("abrupt-stop", overrides)
    cpp = slungsim.Simulation(sc)
    cpp.run()
    law = SlidingModeLaw(cpp.plant)
    py = slungsim.Simulation(sc, controller=law)
    result = py.run()
    assert result.status == "completed"
    assert py.controller_name == "python:sliding_mode_law.SlidingModeLaw"
    a, b = cpp.telemetry(), py.telemetry()
    assert len(a["t"]) == len(b["t"]) == 3001
    worst = max(np.max(np.abs(a[k] - b[k])) for k in a)
    assert worst <= 1e-9, worst
    # and the comparison can fail: without alpha feedback the swing is visibly different
    other = slungsim.Simulation(sc, controller=SlidingModeLaw(cpp.plant, k_alpha_m_s_rad=0.0))
    other.run()
    assert np.max(np.abs(other.telemetry()["alpha"] - a["alpha"])) > 0.1


def test_a_callable_and_an_object_with_update_and_reset_are_both_laws():
    calls = []

    def constant(observation, reference):
        calls.append(observation.t_s)
        return slungsim.Command(0.7 * 9.81, [0.0, 0.0, 0.0])

    class Counting:
        def __init__(self):
            self.resets = 0

        def reset(self):
            self.resets += 1

        def update(self, observation, reference):
            return 0.7 * 9.81, np.zeros(3)

    sc = slungsim.load_scenario("hover", {"duration_s": 1})
    slungsim.Simulation(sc, constant).run()
    # called at every control tick, 250 Hz, t = 0 .. 0.996 s: the fixed-rate callback
    assert len(calls) == 250
    np.testing.assert_allclose(np.diff(calls), 0.004, atol=1e-12)
    law = Counting()
    slungsim.Simulation(sc, law).run()
    assert law.resets == 1


def test_the_command_is_held_between_control_ticks():
    sc = slungsim.load_scenario("hover", {"duration_s": 0.2, "rates.log_hz": 1000})
    sim = slungsim.Simulation(sc, lambda o, r: (1.0 + o.t_s * 1000, (0, 0, 0)))
    sim.run()
    thrust = sim.telemetry()["thrust"]
    # zero-order hold over each 4-tick control period: 1, 1, 1, 1, 5, 5, 5, 5, 9, ...
    np.testing.assert_array_equal(thrust[:12], np.repeat([1.0, 5.0, 9.0], 4))


def failing_law(observation, reference):
    if observation.t_s >= 0.5:
        raise RuntimeError("gain table missing")
    return 0.7 * 9.81, (0.0, 0.0, 0.0)


def test_an_exception_ends_the_run_with_controller_error_and_the_traceback():
    sim = slungsim.Simulation(slungsim.load_scenario("hover", {"duration_s": 5}), failing_law)
    result = sim.run()
    assert result.status == "controller_error"
    assert "Traceback (most recent call last)" in result.message
    assert "RuntimeError: gain table missing" in result.message
    assert "in failing_law" in result.message
    assert result.simulated_time_s == pytest.approx(0.5)
    t = sim.telemetry()["t"]
    assert t[-1] == pytest.approx(0.5) and len(t) == 51  # telemetry kept up to then
    assert sim.summary()["status"] == "controller_error"


@pytest.mark.parametrize("returned, says", [
    ((float("nan"), (0, 0, 0)), "thrust_N is not finite"),
    ((5.0, (0, float("inf"), 0)), "torque_B_Nm is not finite"),
    ((5.0, (0, 0)), "torque_B_Nm has shape (2,), not (3,)"),
    ((5.0, [[0, 0, 0]]), "torque_B_Nm has shape (1, 3), not (3,)"),
    (("5", (0, 0, 0)), "thrust_N is a str, not a number"),
    ((True, (0, 0, 0)), "thrust_N is a bool, not a number"),
    ((5.0, "abc"), "torque_B_Nm is a string"),
    ((5.0,), "1 items instead of 2"),
    (None, "a NoneType is not a command"),
    ({"thrust": 5}, "a dict is not a command"),
])
def test_a_bad_return_value_is_named_in_the_error(returned, says):
    sim = slungsim.Simulation(slungsim.load_scenario("hover", {"duration_s": 1}),
                              lambda o, r: returned)
    result = sim.run()
    assert result.status == "controller_error"
    assert says in result.message, result.message
    assert repr(returned)[:60] in result.message
    assert "expected (thrust_N, torque_B_Nm)" in result.message


def test_something_that_is_not_a_law_is_refused_at_construction():
    with pytest.raises(ValueError, match="controller must be a registered name, a callable"):
        slungsim.Simulation(slungsim.load_scenario("hover"), controller=42)
    with pytest.raises(ValueError, match="unknown controller 'sliding-mod'; known controllers: sliding-mode"):
        slungsim.Simulation(slungsim.load_scenario("hover"), controller="sliding-mod")


def test_ctrl_c_interrupts_a_long_run_and_keeps_the_telemetry():
    sim = slungsim.Simulation(slungsim.load_scenario("hover", {"duration_s": 1e6}))
    timer = threading.Timer(0.3, _thread.interrupt_main)
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        sim.run()
    timer.join()
    assert sim.finished
    result = sim.result()
    assert result.status == "interrupted"
    t = sim.telemetry()["t"]
    assert t[-1] == pytest.approx(sim.time_s)
    assert 0 < sim.time_s < 1e6
    assert len(t) >= 2


def test_ctrl_c_inside_a_python_law_interrupts_too():
    def law(o, r):
        if o.t_s >= 0.2:
            raise KeyboardInterrupt
        return 0.7 * 9.81, (0, 0, 0)

    sim = slungsim.Simulation(slungsim.load_scenario("hover", {"duration_s": 10}), law)
    with pytest.raises(KeyboardInterrupt):
        sim.run()
    assert sim.result().status == "interrupted"
    assert sim.time_s == pytest.approx(0.2, abs=0.0041)


class NoReference:
    def update(self, observation):
        return 0.7 * 9.81, (0, 0, 0)


class ResetWithArgument:
    def update(self, observation, reference):
        return 0.7 * 9.81, (0, 0, 0)

    def reset(self, seed):
        pass


@pytest.mark.parametrize("law, shown", [
    (lambda o: (5.0, (0, 0, 0)), "(o)"),
    (lambda o, r, extra: (5.0, (0, 0, 0)), "(o, r, extra)"),
    (lambda: (5.0, (0, 0, 0)), "()"),
    (NoReference(), "update(observation)"),
], ids=["one-argument", "three-arguments", "none", "update-without-reference"])
def test_a_law_of_the_wrong_arity_is_a_type_error_naming_the_signature(law, shown):
    with pytest.raises(TypeError) as error:
        slungsim.Simulation(slungsim.load_scenario("hover"), controller=law)
    message = str(error.value)
    assert "controller(observation, reference) -> (thrust_N, torque_B_Nm)" in message, message
    assert shown in message, message
    assert "PYBIND11" not in message


def test_a_law_with_defaults_or_varargs_is_accepted_and_a_reset_with_arguments_is_not():
    sc = slungsim.load_scenario("hover", {"duration_s": 0.1})
    for law in (lambda o, r, gain=1.0: (6.867 * gain, (0, 0, 0)), lambda *args: (6.867, (0, 0, 0)),
                lambda o, *rest, **options: (6.867, (0, 0, 0))):
        assert slungsim.Simulation(sc, law).run().status == "completed"
    with pytest.raises(TypeError, match=r"reset\(\) must take no arguments.*reset\(seed\)"):
        slungsim.Simulation(sc, ResetWithArgument())


def test_an_error_raised_by_the_call_itself_is_reported_not_lost():
    # math.hypot has no inspectable signature (so it passes registration) and raises TypeError
    # from C, outside any Python frame: the exception has no traceback, which once hid it behind
    # pybind11's "Unable to convert call argument".
    import math

    result = slungsim.Simulation(slungsim.load_scenario("hover", {"duration_s": 1}),
                                 math.hypot).run()
    assert result.status == "controller_error"
    assert "TypeError: must be real number, not slungsim._core.Observation" in result.message, \
        result.message
    assert "PYBIND11" not in result.message
