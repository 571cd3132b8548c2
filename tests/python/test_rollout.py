"""Batched rollouts: (runs x steps x width) arrays, bit-identical whatever the thread count,
a failing run reported without losing the others, the GIL released while they run."""
import sys
import threading
import time

import numpy as np
import pytest

import orbitank as ot

STEPS = 300


def start_pose(robot):
    plant = ot.Plant(robot)
    X = plant.tcp_pose()
    w = np.sqrt(1 + np.trace(X[:3, :3])) / 2
    R = X[:3, :3]
    quat = [(R[2, 1] - R[1, 2]) / (4 * w), (R[0, 2] - R[2, 0]) / (4 * w),
            (R[1, 0] - R[0, 1]) / (4 * w), w]
    return X[:3, 3], np.array(quat)


def varied_batch(robot):
    p0, quat = start_pose(robot)
    runs = 5
    ref = np.zeros((runs, STEPS, 7))
    for r in range(runs):
        ref[r, :, :3] = p0 + [0.0, 0.0, 0.005 * r]
        ref[r, :, 3:] = quat
    q0 = np.tile(robot.q_home, (runs, 1))
    q0[:, 0] += np.linspace(-0.05, 0.05, runs)
    plants = [{"seed": r, "plant": {"sensors": {"tau": {"noise_stddev": 0.01 * r}}}} for r in range(runs)]
    plants[3] = {"plant": {"rate_hz": 3}}  # invalid: this run fails, the others run
    controllers = [{"tank": {"epsilon": 0.1 + 0.05 * r}} for r in range(runs)]
    return dict(plant=plants, controller=controllers, initial_q=q0, reference=ref)


def test_results_do_not_depend_on_the_thread_count():
    robot = ot.builtin_robot()
    batch = varied_batch(robot)
    one = ot.rollout(robot, STEPS, jobs=1, **batch)
    for jobs in (2, 3, 0):
        other = ot.rollout(robot, STEPS, jobs=jobs, **batch)
        assert other["status"] == one["status"] and other["message"] == one["message"]
        for name, arr in one.items():
            if isinstance(arr, np.ndarray):
                assert np.array_equal(arr, other[name], equal_nan=True), (name, jobs)


def test_a_failing_run_keeps_the_others():
    robot = ot.builtin_robot()
    out = ot.rollout(robot, STEPS, jobs=2, **varied_batch(robot))
    assert out["status"] == ["ok", "ok", "ok", "error", "ok"]
    assert out["message"][3] == ("<dict>: plant.rate_hz: must be an integer multiple of "
                                 "controller.rate_hz (4000 Hz), got 3")
    assert np.isnan(out["q"][3]).all()
    for r in (0, 1, 2, 4):
        assert np.isfinite(out["q"][r]).all() and out["message"][r] == ""
    assert out["q"].shape == (5, STEPS, robot.model.nq)
    assert out["u"].shape == (5, STEPS, robot.njoints) and out["t"].shape == (5, STEPS)
    # The runs differ as their inputs do: initial joint 1 and the reference height.
    ok = [0, 1, 2, 4]
    q1 = robot.q_home[0] + np.linspace(-0.05, 0.05, 5)[ok]
    np.testing.assert_allclose(out["q"][ok, 0, 7], q1, rtol=0, atol=1e-15)
    assert out["tcp"][4, -1, 2] > out["tcp"][0, -1, 2]


def test_a_rollout_run_equals_plant_run():
    robot = ot.builtin_robot()
    batch = varied_batch(robot)
    out = ot.rollout(robot, STEPS, jobs=2, **batch)
    r = 2
    plant = ot.Plant(robot, batch["plant"][r])
    plant.reset(plant.rest_state(batch["initial_q"][r]))
    cascade = ot.ControlCascade(robot, batch["controller"][r])
    single = plant.run(STEPS, cascade, reference=batch["reference"][r])
    for name in ("q", "u", "tau", "tank_energy", "tcp"):
        assert np.array_equal(single[name], out[name][r]), name


def test_open_loop_commands_and_argument_checks():
    robot = ot.builtin_robot()
    n = robot.njoints
    u = np.zeros((3, 100, n))
    u[1, :, 0] = 40.0
    u[2, 50:, :] = np.inf  # diverges / is rejected at tick 50
    out = ot.rollout(robot, 100, commands=u, jobs=2)
    assert out["status"][:2] == ["ok", "ok"] and out["status"][2] == "bad command"
    assert np.isnan(out["q"][2, 51:]).all() and np.isfinite(out["q"][2, :51]).all()
    assert out["theta"][1, -1, 0] > out["theta"][0, -1, 0] + 1e-4  # the torque turned motor 1
    np.testing.assert_array_equal(out["u"][1, :, 0], 40.0)
    with pytest.raises(ValueError, match="3 runs, other arguments have 2"):
        ot.rollout(robot, 100, plant=[{}, {}], commands=u)
    with pytest.raises(ValueError, match="commands: expected shape"):
        ot.rollout(robot, 99, commands=u)
    with pytest.raises(ValueError, match="give a controller or commands"):
        ot.rollout(robot, 10)


def test_the_gil_is_released_while_runs_run():
    robot = ot.builtin_robot()
    plant = ot.Plant(robot)
    cascade = ot.ControlCascade(robot)
    state = {"inside": False, "done": False}

    def work():
        state["inside"] = True
        plant.run(8000, cascade)
        state["done"] = True

    # Iterations of a bare Python loop in a short time slice, for scale.
    t0, calib = time.perf_counter(), 0
    while time.perf_counter() - t0 < 0.02:
        calib += 1
    old = sys.getswitchinterval()
    sys.setswitchinterval(0.001)
    try:
        worker = threading.Thread(target=work)
        worker.start()
        during = 0
        while not state["done"]:
            if state["inside"]:
                during += 1
        worker.join()
    finally:
        sys.setswitchinterval(old)
    # Holding the GIL, the worker would leave this thread at most a few switch intervals (1 ms)
    # of its 8000 ticks; released, this loop runs all along (> 20 ms worth).
    assert during > calib


def test_a_long_run_stops_on_ctrl_c():
    import os
    import signal
    robot = ot.builtin_robot()
    plant = ot.Plant(robot)
    cascade = ot.ControlCascade(robot)
    steps = 80000  # 20 s simulated: seconds of CPU
    timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            plant.run(steps, cascade)
    finally:
        timer.cancel()
    assert 0.0 < plant.time < steps * plant.control_dt - 1.0  # it stopped early
    assert plant.status == "ok"  # and the plant is usable
    assert plant.run(10, cascade)["status"] == "ok"
