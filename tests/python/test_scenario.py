"""Scenarios and campaigns from Python: loading (name, file, dict), running them as the CLI does
(metrics, time series), a closed loop written in Python that reproduces the CLI's run, and a
campaign's table."""
import json
import os
import subprocess

import numpy as np
import pytest

import orbitank as ot

NAME = "step_response/multi_rate"


def python_closed_loop(name):
    """The runner's loop written with the step API: reference, sense, update, step."""
    setup = ot.ScenarioSetup(name)
    plant, ctrl, traj = setup.plant, setup.controller, setup.trajectory
    s = ot.scenario(name)
    ticks = round(s.duration / plant.control_dt)
    m = plant.sense()
    ctrl.activate(m)
    ep, u_abs, tank = [], [], []
    for k in range(ticks + 1):
        ref = traj.evaluate(plant.time)
        ctrl.set_cartesian_reference(ref)
        plant.sense(m)
        u = ctrl.update(m)
        ep.append(np.linalg.norm(plant.tcp_pose()[:3, 3] - ref[:3]))
        u_abs.append(np.abs(u).max())
        tank.append(ctrl.diagnostics.tank_energy)
        if k == ticks:
            break
        assert plant.step(u) == "ok"
    ep = np.array(ep)
    return {"max_position_error": ep.max(), "rms_position_error": np.sqrt(np.mean(ep ** 2)),
            "final_position_error": ep[-1], "max_motor_torque": max(u_abs),
            "final_tank_energy": tank[-1], "min_tank_energy": min(tank), "ticks": ticks + 1}


def cli_summary(tmp_path, name):
    """summary.json of `orbitank run` for the scenario (all its variants run)."""
    cli = os.environ.get("ORBITANK_CLI")
    if not cli:
        pytest.skip("ORBITANK_CLI not set (run through ctest)")
    out = tmp_path / "cli"
    subprocess.run([cli, "run", name.split("/")[0], "-o", str(out), "--no-plots", "-q"],
                   check=True, capture_output=True)
    with open(out / name / "summary.json") as f:  # out/<scenario>/<variant>/
        return json.load(f)


def test_python_closed_loop_matches_the_cli(tmp_path):
    mine = python_closed_loop(NAME)
    run = ot.run_scenario(NAME)  # RunScenario, as `orbitank run` (full-precision metrics)
    assert run.status == "completed" and run.passed
    for key in ("max_position_error", "rms_position_error", "final_position_error",
                "max_motor_torque", "final_tank_energy", "min_tank_energy"):
        assert mine[key] == pytest.approx(run.metrics[key], rel=1e-9, abs=1e-12), key
    assert run.metrics["ticks"] == mine["ticks"]
    cli = cli_summary(tmp_path, NAME)["metrics"]
    for key, value in cli.items():  # summary.json holds 9 significant digits
        if key.startswith("compute_time") or value is None:
            continue
        assert run.metrics[key] == pytest.approx(value, rel=1e-8, abs=1e-12), key
    for key in ("max_position_error", "rms_position_error", "max_motor_torque"):
        assert mine[key] == pytest.approx(cli[key], rel=1e-8), key


def test_run_result_time_series_and_summary():
    r = ot.run_scenario(NAME)
    assert repr(r).startswith(f"<orbitank.ScenarioResult '{NAME}' completed PASS")
    ts = r.timeseries
    n = len(ts["t"])
    assert n == r.summary["csv_rows"] and n > 100
    for name, col in ts.items():
        assert col.dtype == np.float64 and col.shape == (n,), name
    assert {"t", "p_x", "e_p_norm", "u_1", "tank_T"} <= set(ts)
    assert np.max(ts["e_p_norm"][ts["t"] >= 0]) <= r.metrics["max_position_error"] * (1 + 1e-8)
    assert list(r.units) == list(ts)  # every column, in order, with its unit
    assert (r.units["t"], r.units["e_p_norm"], r.units["u_1"], r.units["tank_T"]) == \
        ("s", "m", "Nm", "J")
    assert all(r.units.values()), [k for k, u in r.units.items() if not u]
    try:
        import pandas
    except ImportError:
        return
    df = pandas.DataFrame(ts)
    assert df.shape == (n, len(ts))


def test_scenarios_from_names_files_and_dicts(tmp_path):
    assert "step_response" in ot.builtin_scenarios()
    variants = ot.load_scenario("step_response")
    assert [v.full_name for v in variants][0] == NAME
    path = tmp_path / "short.yaml"
    path.write_text("extends: step_response\nduration: 0.2\n")
    from_file = ot.load_scenario(str(path))
    assert from_file[0].duration == 0.2
    s = ot.scenario({"extends": "step_response", "duration": 0.2,
                     "controller": {"tank": {"epsilon": 0.2}}})
    assert s.duration == 0.2 and s.controller_type == "cascade"
    assert "epsilon: 0.2" in s.to_yaml()
    with pytest.raises(ValueError, match="has variants, name one"):
        ot.scenario("step_response")
    with pytest.raises(ot.ConfigError, match=r"^<dict>: duratio: unknown key"):
        ot.scenario({"duratio": 1})
    with pytest.raises(ot.ConfigError, match="no scenario file 'nope'"):
        ot.scenario("nope")
    r = ot.run_scenario(str(path) + "/multi_rate", sets=["duration=0.25"])
    assert r.metrics["simulated_time"] == pytest.approx(0.25)


def test_several_scenarios_on_threads_keep_a_bad_one_apart():
    good = {"extends": "step_response", "duration": 0.2}
    bad = {"controller": {"tank": {"epsilon": -1}}}
    results = ot.run_scenarios([good, bad, good], jobs=2)
    assert [r.status for r in results] == ["completed", "error", "completed"]
    assert results[1].message == "<dict>: controller.tank.epsilon: must be > 0 J, got -1"
    for key, value in results[0].metrics.items():
        if not key.startswith("compute_time"):
            assert np.array_equal(value, results[2].metrics[key], equal_nan=True), key
    assert np.array_equal(results[0].timeseries["q_1"], results[2].timeseries["q_1"])


def test_campaign_table(tmp_path):
    spec = {"name": "py_small", "base": "step_response", "variant": "multi_rate", "runs": 3,
            "seed": 7, "set": {"duration": 0.3},
            "parameters": {"plant.perturbation.link_mass_scale": {"uniform": [0.9, 1.1]}}}
    c = ot.run_campaign(spec, str(tmp_path / "camp"), jobs=2)
    t = c.table
    assert c.executed == 3 and list(t["id"]) == ["r000000", "r000001", "r000002"]
    assert t["index"].dtype == np.int64 and t["seed"].dtype == np.uint64
    assert t["passed"].dtype == bool
    scale = t["param.plant.perturbation.link_mass_scale"]
    assert scale.dtype == np.float64 and ((0.9 <= scale) & (scale <= 1.1)).all()
    assert len(set(scale)) == 3
    assert os.path.exists(tmp_path / "camp" / "runs.csv")
    assert c.summary["runs"] == 3
    # The same campaign again from its log: nothing executed, the same table.
    again = ot.run_campaign(spec, str(tmp_path / "camp"), jobs=1)
    assert again.executed == 0
    assert np.array_equal(again.table["max_position_error"], t["max_position_error"])
    with pytest.raises(ot.ConfigError):
        ot.run_campaign({"base": "nope"}, str(tmp_path / "bad"))


def test_the_setup_builds_the_plant_as_the_runner():
    s = {"extends": "step_response", "duration": 0.25, "plant": {"max_omega_h": 0.1}}
    setup = ot.ScenarioSetup(s)
    run = ot.run_scenario(s)
    substeps = run.summary["plant_step"]["substeps"]
    assert substeps > 2 and setup.plant.substeps == substeps
    assert ot.Plant(setup.robot, {"plant": {"max_omega_h": 0.1}}).substeps == substeps
    assert repr(setup).startswith("<orbitank.ScenarioSetup 'caesar_like', controller 'cascade'")
    assert repr(setup.trajectory).startswith("<orbitank.Trajectory 1 segments")
    assert repr(setup.controller.diagnostics).startswith("<orbitank.CascadeDiagnostics t=0")
