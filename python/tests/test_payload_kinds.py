"""Payloads as data through Python: a chain's and a cable's columns, the payload block a
controller sees, and a snapshot of a slack cable restored bit for bit."""

import numpy as np

import slungsim


def test_a_chain_logs_every_link_and_its_law_sees_every_link():
    sc = slungsim.load_scenario("long-cable-abrupt-stop", overrides={"duration_s": "1"})
    names = [c[0] for c in slungsim.telemetry_columns(sc)]
    assert names[:47] == [c[0] for c in slungsim.telemetry_columns()]
    assert names[47:] == [f"link{i}_{a}" for i in range(1, 7) for a in "xyz"]
    seen = []

    def hover(obs, ref):
        seen.append(obs)
        return (0.73 * 9.81, (0.0, 0.0, 0.0))

    sim = slungsim.Simulation(sc, hover)
    sim.run(1.0)
    t = sim.telemetry()
    assert list(t) == names
    obs = seen[-1]
    assert obs.link_dir_W.shape == (6, 3)
    assert np.allclose(np.linalg.norm(obs.link_dir_W, axis=1), 1.0, atol=1e-12)
    # alpha is the angle of the direction at the attachment (MODEL.md: atan2(d_x, -d_z)).
    d = obs.attachment_dir_W
    assert np.array_equal(d, obs.link_dir_W[0])
    assert abs(obs.alpha_rad - np.arctan2(d[0], -d[2])) < 1e-12
    # The load is at the end of the last link: the link ends chain up to it in the telemetry.
    ends = np.array([[t[f"link{i}_{a}"][-1] for a in "xyz"] for i in range(1, 7)])
    assert np.allclose(ends[-1], [t["mass_x"][-1], t["mass_y"][-1], t["mass_z"][-1]])
    lengths = np.linalg.norm(np.diff(ends, axis=0), axis=1)
    assert np.allclose(lengths, 0.5, atol=1e-9)


def test_a_slack_cable_snapshot_continues_bit_for_bit():
    sc = slungsim.load_scenario("slack-cable-liftoff", overrides={"duration_s": "3"})
    sim = slungsim.Simulation(sc)
    sim.step(400)  # slack: the vehicle is still climbing alone
    snapshot = sim.state()
    sim.run(3.0)
    first = sim.telemetry()
    summary = sim.summary()["payload"]
    # The line came taut (one snatch, a one-step impulse far above the weight) after the
    # snapshot: slack at 0.4 s, taut at the end.
    assert summary["snatches"] == 1 and summary["first_taut_time_s"] > 0.4
    assert summary["max_tension_N"] > 10 * 0.1 * 9.81
    assert first["cable_distance"][40] < 1.5 - 0.1 and abs(first["cable_distance"][-1] - 1.5) < 1e-6
    assert (first["tension"] >= 0).all()
    sim.set_state(snapshot)
    sim.run(3.0)
    again = sim.telemetry()
    assert sim.summary()["payload"] == summary
    for name in ("z", "mass_z", "tension", "cable_distance", "alpha"):
        assert np.array_equal(first[name], again[name]), name
