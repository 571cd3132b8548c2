"""Plant and ControlCascade from Python: dicts on the scenario schema (same validation and
messages as a scenario file), the step API, the batch API and their agreement."""
import os
import subprocess

import numpy as np
import pytest

import orbitank as ot


def cli_error(tmp_path, text):
    """The CLI's message for a scenario file (without its 'error: file:line:col: ' prefix)."""
    cli = os.environ.get("ORBITANK_CLI")
    if not cli:
        pytest.skip("ORBITANK_CLI not set (run through ctest)")
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    r = subprocess.run([cli, "check", str(path)], capture_output=True, text=True)
    assert r.returncode == 1
    line = r.stderr.strip().splitlines()[-1]
    assert line.startswith("error: " + str(path) + ":")
    return line.split(": ", 2)[2]


def dict_error(make):
    with pytest.raises(ot.ConfigError) as e:
        make()
    msg = str(e.value)
    assert msg.startswith("<dict>: ")
    return msg[len("<dict>: "):]


@pytest.mark.parametrize("yaml_text, params", [
    ("controller:\n  tank:\n    epsilon: 0\n", {"tank": {"epsilon": 0}}),
    ("controller:\n  tank:\n    epsilonn: 1\n", {"tank": {"epsilonn": 1}}),
    ("controller:\n  mode: fast\n", {"mode": "fast"}),
    ("controller:\n  model_divider: 0\n", {"model_divider": 0}),
    ("controller:\n  rate_hz: 5\n", {"rate_hz": 5}),
    ("controller:\n  tank: 3\n", {"tank": 3}),
])
def test_cascade_dict_errors_match_the_cli(tmp_path, yaml_text, params):
    robot = ot.builtin_robot()
    assert dict_error(lambda: ot.ControlCascade(robot, params)) == cli_error(tmp_path, yaml_text)


@pytest.mark.parametrize("yaml_text, config", [
    ("plant:\n  rate_hz: 3\n", {"plant": {"rate_hz": 3}}),
    ("plant:\n  sensors:\n    delay_ticks: x\n", {"plant": {"sensors": {"delay_ticks": "x"}}}),
    ("plant:\n  friction_model: sticky\n", {"plant": {"friction_model": "sticky"}}),
])
def test_plant_dict_errors_match_the_cli(tmp_path, yaml_text, config):
    robot = ot.builtin_robot()
    assert dict_error(lambda: ot.Plant(robot, config)) == cli_error(tmp_path, yaml_text)


def test_dict_values_reach_the_parameters():
    robot = ot.builtin_robot()
    c = ot.ControlCascade(robot, {"rate_hz": 2000, "mode": "position",
                                  "tank": {"epsilon": np.float64(0.25)}})
    assert c.rate_hz == 2000 and c.dt == 1 / 2000 and c.mode == "position"
    p = ot.Plant(robot, {"controller": {"rate_hz": 2000}, "plant": {"rate_hz": 8000}})
    assert p.control_dt == 1 / 2000 and p.substeps == 4
    with pytest.raises(ot.ConfigError, match="not a key here"):
        ot.Plant(robot, {"trajectory": {"kind": "hold"}})
    with pytest.raises(ot.ConfigError, match=r"unknown controller type 'nonexistent' \(known: "):
        ot.ControlCascade(robot, {"type": "nonexistent"})
    with pytest.raises(TypeError, match="expected a dict"):
        ot.ControlCascade(robot, [1, 2])


def closed_loop_python(steps, target_offset):
    robot = ot.builtin_robot()
    plant = ot.Plant(robot)
    cascade = ot.ControlCascade(robot)
    X = plant.tcp_pose()
    X[:3, 3] += target_offset
    cascade.set_cartesian_reference(X)
    m = ot.Measurement(robot.njoints)
    q, u = [], []
    for _ in range(steps):
        plant.sense(m)
        cmd = cascade.update(m)
        q.append(plant.state.q)
        u.append(cmd.copy())
        assert plant.step(cmd) == "ok"
    return np.array(q), np.array(u), plant, X




def test_batch_run_matches_the_step_loop():
    steps = 400
    offset = [0.0, 0.0, 0.02]
    q_py, u_py, plant_py, X = closed_loop_python(steps, offset)
    robot = ot.builtin_robot()
    plant = ot.Plant(robot)
    cascade = ot.ControlCascade(robot)
    cascade.set_cartesian_reference(X)
    out = plant.run(steps, cascade)
    assert out["status"] == "ok" and out["ticks"] == steps
    assert np.array_equal(out["q"], q_py) and np.array_equal(out["u"], u_py)
    assert np.array_equal(plant.state.q, plant_py.state.q)
    assert out["t"].shape == (steps,) and out["q"].shape == (steps, robot.model.nq)
    assert out["tcp"].shape == (steps, 7) and out["tau_d"].shape == (steps, robot.njoints)
    # The arm moves towards the target and the controller reports its error.
    assert out["position_error"][-1] < out["position_error"][0]
    for name, arr in out.items():
        if isinstance(arr, np.ndarray):
            assert arr.dtype == np.float64 and arr.flags["C_CONTIGUOUS"], name


def test_batch_reference_sequence_drives_the_cascade():
    robot = ot.builtin_robot()
    plant = ot.Plant(robot)
    cascade = ot.ControlCascade(robot)
    X = plant.tcp_pose()
    steps = 200
    ref = np.zeros((steps, 7))
    ref[:, :3] = X[:3, 3] + np.array([0, 0, 0.01])
    from_matrix = np.array(X[:3, :3])
    # quaternion x y z w of the start orientation (trace > 0 for the built-in start pose?)
    w = np.sqrt(max(0.0, 1 + np.trace(from_matrix))) / 2
    assert w > 0.1
    ref[:, 3:7] = [(from_matrix[2, 1] - from_matrix[1, 2]) / (4 * w),
                   (from_matrix[0, 2] - from_matrix[2, 0]) / (4 * w),
                   (from_matrix[1, 0] - from_matrix[0, 1]) / (4 * w), w]
    out = plant.run(steps, cascade, reference=ref)
    d = cascade.diagnostics
    np.testing.assert_allclose(d.X_WD[:3, 3], ref[-1, :3], atol=1e-15)
    np.testing.assert_allclose(d.X_WD[:3, :3], from_matrix, atol=1e-12)
    assert out["status"] == "ok"
    with pytest.raises(ValueError, match="reference: expected shape"):
        plant.run(steps, cascade, reference=ref[:, :6])
    with pytest.raises(ValueError, match="give a controller or open-loop commands"):
        plant.run(steps)


def test_open_loop_and_failures_are_reported():
    robot = ot.builtin_robot()
    plant = ot.Plant(robot)
    n = robot.njoints
    u = np.zeros((50, n))
    u[25:] = np.nan  # a bad command stops the plant, the rows after it are NaN
    out = plant.run(50, commands=u)
    assert out["status"] == "bad command" and out["ticks"] == 26
    assert out["message"].startswith("bad command: ")
    assert np.isfinite(out["q"][:26]).all() and np.isnan(out["q"][26:]).all()
    state = plant.state  # a rejected command does not advance the state
    np.testing.assert_array_equal(state.q, out["q"][25])
    assert state.t == out["t"][25]
    plant.reset(plant.rest_state())
    assert plant.status == "ok" and plant.time == 0.0
    assert plant.step(np.zeros(n)) == "ok"
    with pytest.raises(ValueError):
        plant.rest_state(np.zeros(3))


def test_measurement_and_state_views():
    robot = ot.builtin_robot()
    plant = ot.Plant(robot)
    m = plant.sense()
    theta = m.theta
    np.testing.assert_array_equal(theta, robot.q_home)  # at rest, no load in orbit
    theta[0] = 0.5  # a writable view of the C++ member
    assert m.theta[0] == 0.5
    with pytest.raises(ValueError, match="theta: expected 7 values, got 3"):
        m.theta = np.zeros(3)
    assert plant.sense(m) is m and m.theta[0] == robot.q_home[0]  # filled in place
    s = plant.state
    s.q[0] = 123.0  # a copy of the plant's state, writable
    assert s.q[0] == 123.0 and plant.state.q[0] != 123.0
    assert repr(plant).startswith("<orbitank.Plant 'caesar_like' t=0.000000 rate_hz=4000")
    assert repr(m) == "<orbitank.Measurement t=0.000000 njoints=7>"
    assert set(plant.energy) >= {"total", "actuator_work", "residual"}
    assert plant.data.M.shape == (13, 13)
