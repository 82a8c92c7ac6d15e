"""state() / set_state(): bit-identical continuation, also with noise and turbulence on; the
telemetry keeps the rows before the restored tick."""

import copy

import numpy as np
import pytest

import slungsim
from conftest import REPO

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
    with pytest.raises(ValueError, match="payload.beta_enabled: false here, true in the state"):
        planar.set_state(gimbal.state())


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


# Pairs of scenarios whose states have the same shape (same bodies, joints and streams), so only
# the fingerprint tells them apart, and a key the error must name.
SAME_SHAPE = [
    (("hover", {}), ("abrupt-stop", {}), "reference.kind: sawtooth-velocity here, setpoint in the state"),
    (("hover", {}), ("x-frame-hover", {}), "vehicle.rotors.arms[0].angle_rad"),
    (("hover", {"ground.enabled": True, "ground.height_m": -1}), ("hover", {"ground.height_m": -1}),
     "ground.enabled: false here, true in the state"),
    (("hover", {"controller.gains.k_alpha_m_s_rad": 0.5}), ("hover", {}),
     "controller.gains.k_alpha_m_s_rad"),
]


@pytest.mark.parametrize("source, target, key", SAME_SHAPE,
                         ids=["hover-into-abrupt-stop", "plus-into-x", "ground-on-into-off",
                              "other-gains"])
def test_a_state_from_another_scenario_of_the_same_shape_is_refused(source, target, key):
    there = slungsim.Simulation(slungsim.load_scenario(*source))
    there.step(100)
    here = slungsim.Simulation(slungsim.load_scenario(*target))
    state = there.state()
    assert state.fingerprint != here.fingerprint
    with pytest.raises(ValueError) as error:
        here.set_state(state)
    message = str(error.value)
    assert "another scenario" in message and key in message, message
    assert state.fingerprint in message and here.fingerprint in message
    assert here.tick == 0  # nothing was restored


def test_a_state_from_a_registered_law_does_not_go_into_a_python_law():
    cpp = slungsim.Simulation(slungsim.load_scenario("hover"))
    py = slungsim.Simulation(slungsim.load_scenario("hover"), lambda o, r: (6.867, (0, 0, 0)))
    with pytest.raises(ValueError, match="controller.name: python here, sliding-mode in the state"):
        py.set_state(cpp.state())


def test_the_same_parameters_from_another_file_or_seed_are_the_same_scenario(tmp_path):
    # The seed is left out of the fingerprint because a State carries every random stream: a
    # noisy state restored into a Simulation of another seed continues exactly as its own run.
    copy_path = tmp_path / "my-abrupt-stop.yaml"
    copy_path.write_text((REPO / "worlds" / "abrupt-stop.yaml").read_text())
    sc = slungsim.load_scenario("abrupt-stop", EVERYTHING)
    original = slungsim.Simulation(sc)
    original.step(1500)
    snapshot = original.state()
    original.run()
    other = slungsim.Simulation(slungsim.load_scenario(copy_path, {**EVERYTHING, "seed": 99}))
    assert other.fingerprint == original.fingerprint == snapshot.fingerprint
    other.set_state(snapshot)
    other.run()
    tail = {k: v[original.telemetry()["t"] >= 1.5] for k, v in original.telemetry().items()}
    same_bits(tail, other.telemetry())


def test_the_same_gains_by_preset_or_written_out_are_the_same_scenario():
    by_preset = slungsim.load_scenario("hover", {"controller.preset": "no-alpha-feedback"})
    written = slungsim.load_scenario("hover", {"controller.gains.k_alpha_m_s_rad": 0.0,
                                               "controller.gains.k_beta_m_s_rad": 0})
    assert slungsim.Simulation(by_preset).fingerprint == slungsim.Simulation(written).fingerprint


def hover_law(o, r):
    return 0.7 * 9.81, (0.0, 0.0, 0.0)


@pytest.mark.parametrize("call", ["set_state", "state", "step", "run"])
def test_the_simulation_cannot_be_driven_from_inside_its_own_controller(call):
    # The law runs in the middle of a tick (sensors read, command not yet applied): a state
    # taken, restored or stepped there would not be a tick boundary. The call raises, and like
    # any exception in a controller that ends the run as controller_error, the same everywhere.
    sc = slungsim.load_scenario("hover", {"duration_s": 1})
    sim = None
    start = slungsim.Simulation(sc, hover_law).state()

    def law(o, r):
        if o.t_s >= 0.5:
            {"set_state": lambda: sim.set_state(start), "state": sim.state,
             "step": sim.step, "run": sim.run}[call]()
        return hover_law(o, r)

    sim = slungsim.Simulation(sc, law)
    result = sim.run()
    assert result.status == "controller_error"
    assert sim.summary()["status"] == "controller_error"
    assert f"Simulation.{call}() cannot be called from inside its controller" in result.message
    assert result.simulated_time_s == pytest.approx(0.5)
    # and between steps the same calls work
    sim2 = slungsim.Simulation(sc, hover_law)
    sim2.run(until_s=0.5)
    sim2.set_state(start)
    assert sim2.tick == 0 and sim2.run().status == "completed"


# One override per parameter group the fingerprint writes (every struct of the resolved
# scenario), and the fingerprint key it must change. A group the fingerprint forgot would let
# states of scenarios that differ only there pass for each other.
FINGERPRINTED = [
    ("hover", {"duration_s": 21}, "duration_s"),
    ("hover", {"gravity_m_s2": 9.8}, "gravity_m_s2"),
    ("hover", {"rates.physics_hz": 2000}, "rates.physics_hz"),
    ("hover", {"rates.control_hz": 500}, "rates.control_period_ticks"),
    ("hover", {"rates.log_hz": 50}, "rates.log_period_ticks"),
    ("hover", {"vehicle.mass_kg": 0.61}, "vehicle.mass_kg"),
    ("hover", {"vehicle.inertia_kgm2": [0.0075, 0.0075, 0.014]}, "vehicle.inertia_kgm2"),
    ("hover", {"vehicle.collision_radius_m": 0.06}, "vehicle.collision_radius_m"),
    ("hover", {"vehicle.rotors.arm_length_m": 0.17}, "vehicle.rotors.arm_length_m"),
    ("hover", {"vehicle.rotors.max_thrust_N": 4.5}, "vehicle.rotors.max_thrust_N"),
    ("hover", {"vehicle.rotors.motor_time_constant_s": 0.02},
     "vehicle.rotors.motor_time_constant_s"),
    ("hover", {"vehicle.rotors.yaw_moment_per_thrust_m": 0.02},
     "vehicle.rotors.yaw_moment_per_thrust_m"),
    ("hover", {"vehicle.rotors.thrust_coefficient_N_s2": 2e-6},
     "vehicle.rotors.thrust_coefficient_N_s2"),
    ("hover", {"payload.mass_kg": 0.11}, "payload.mass_kg"),
    ("hover", {"payload.rod_length_m": 0.25}, "payload.rod_length_m"),
    ("hover", {"payload.rod_mass_kg": 0.01}, "payload.rod_mass_kg"),
    ("hover", {"payload.bob_radius_m": 0.02}, "payload.bob_radius_m"),
    ("hover", {"payload.hinge_offset_m": 0.02}, "payload.hinge_offset_m"),
    ("hover", {"payload.alpha_limit.fatal": True}, "payload.alpha_limit.fatal"),
    ("hover", {"payload.alpha_limit.angle_rad": 0.7}, "payload.alpha_limit.angle_rad"),
    ("hover", {"payload.alpha_limit.enabled": False}, "payload.alpha_limit.enabled"),
    ("hover", {"payload.bearing_friction_Nm_s": 0.001}, "payload.bearing_friction_Nm_s"),
    ("long-cable-abrupt-stop", {"payload.length_m": 3.1}, "payload.chain[5].length_m"),
    ("long-cable-abrupt-stop", {"payload.line_mass_kg": 0.04}, "payload.chain[0].line_mass_kg"),
    ("long-cable-abrupt-stop", {"payload.link_mass_kg": 0.01}, "payload.chain[2].mass_kg"),
    ("long-cable-abrupt-stop", {"payload.links": 7}, "payload.chain.links"),
    ("slack-cable-liftoff", {"payload.length_m": 1.6}, "payload.cable.length_m"),
    ("slack-cable-liftoff", {"payload.elastic.stiffness_EA_N": 500},
     "payload.cable.elastic.stiffness_EA_N"),
    ("hover", {"input_noise.thrust_variance_N2": 0.1}, "input_noise.thrust_variance_N2"),
    ("hover", {"input_noise.torque_variance_Nm2": 0.001}, "input_noise.torque_variance_Nm2"),
    ("hover", {"limits.max_speed_m_s": 100}, "limits.max_speed_m_s"),
    ("hover", {"limits.max_touchdown_speed_m_s": 3}, "limits.max_touchdown_speed_m_s"),
    ("slack-cable-liftoff", {"ground.friction": 0.5}, "ground.friction"),
    ("slack-cable-liftoff", {"ground.restitution": 0.5}, "ground.restitution"),
    ("hover", {"initial.velocity_m_s": [0.1, 0, 0]}, "initial.velocity_m_s"),
    ("hover", {"initial.roll_rad": 0.01}, "initial.roll_rad"),
    ("hover", {"initial.body_rate_rad_s": [0, 0.1, 0]}, "initial.body_rate_rad_s"),
    ("hover", {"initial.alpha_rate_rad_s": 0.1}, "initial.alpha_rate_rad_s"),
    ("slack-cable-liftoff", {"initial.load_distance_m": 0.9}, "initial.load_distance_m"),
    ("hover", {"sensors.velocity_noise_m_s": 0.01}, "sensors.velocity_noise_m_s"),
    ("hover", {"sensors.body_rate_noise_rad_s": 0.01}, "sensors.body_rate_noise_rad_s"),
    ("hover", {"sensors.alpha_rate_bias_rad_s": 0.01}, "sensors.alpha_rate_bias_rad_s"),
    ("hover", {"sensors.jitter_max_ticks": 2}, "sensors.jitter_max_ticks"),
    ("hover", {"wind.mean.speed_m_s": 2}, "wind.mean.speed_m_s"),
    ("hover", {"wind.mean.speed_m_s": 2, "wind.mean.from_azimuth_deg": 90},
     "wind.mean.from_azimuth_deg"),
    ("hover", {"wind.turbulence.wind20ft_m_s": 3}, "wind.turbulence.wind20ft_m_s"),
    ("hover", {"wind.turbulence.wind20ft_m_s": 3, "wind.turbulence.min_airspeed_m_s": 2},
     "wind.turbulence.min_airspeed_m_s"),
    ("hover", {"wind.shear.kind": "power_law"}, "wind.shear.kind"),
    ("outdoor-sawtooth", {"wind.gusts": "[{onset_s: 3, duration_s: 2, amplitude_m_s: [5, 0, 0]}]"},
     "wind.gusts[0].onset_s"),
    ("hover", {"drag.mass_diameter_m": 0.05}, "drag.mass_diameter_m"),
    ("hover", {"drag.rotor_drag_N_s_m": [0.01, 0.01, 0]}, "drag.rotor_drag_N_s_m"),
    ("hover", {"drag.air_density_kg_m3": 1.2}, "drag.air_density_kg_m3"),
    ("hover", {"reference.position_m": [2, 0, 4]}, "reference.position_m"),
    ("hover", {"reference.yaw_rad": 0.1}, "reference.yaw_rad"),
    ("abrupt-stop", {"reference.v_max_m_s": 7}, "reference.v_max_m_s"),
    ("abrupt-stop", {"reference.cycles": 2}, "reference.cycles"),
    ("forward", {"reference.velocity_m_s": [2, 0, 0]}, "reference.velocity_m_s"),
    ("hover", {"reference.kind": "waypoints",
               "reference.waypoints": "[{t_s: 1, position_m: [2, 0, 5]}]"},
     "reference.waypoints[0].position_m"),
    ("hover", {"controller.gains.k_z_N": 0.5}, "controller.gains.k_z_N"),
    ("hover", {"controller.name": "pid-cascade"}, "controller.name"),
]


@pytest.mark.parametrize("world, overrides, key", FINGERPRINTED,
                         ids=[key for _, _, key in FINGERPRINTED])
def test_every_parameter_group_is_in_the_fingerprint(world, overrides, key):
    before = slungsim.Simulation(slungsim.load_scenario(world))
    after = slungsim.Simulation(slungsim.load_scenario(world, overrides))
    changed = {k for (k, a), (_, b) in zip(before._fingerprint_parameters(),
                                           after._fingerprint_parameters()) if a != b}
    changed |= {k for k, _ in after._fingerprint_parameters()} ^ \
        {k for k, _ in before._fingerprint_parameters()}
    assert key in changed, sorted(changed)
    assert before.fingerprint != after.fingerprint


def test_the_seed_and_the_names_are_not_in_the_fingerprint():
    a = slungsim.Simulation(slungsim.load_scenario("hover"))
    b = slungsim.Simulation(slungsim.load_scenario("hover", {"seed": 12345, "name": "other",
                                                             "description": "another text"}))
    assert a.fingerprint == b.fingerprint
    assert a._fingerprint_parameters() == b._fingerprint_parameters()
