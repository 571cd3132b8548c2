"""Overhead of the Python bindings (docs/benchmarks.md, "Python"): CPU time per call of bound
dynamics functions against the C++ Google Benchmark of the same call, a Python step loop against
real time, and the batch API / run_scenario against the CLI on the same scenario.

    PYTHONPATH=build/python python3 benchmarks/python/bench_overhead.py build

CPU times (time.process_time, getrusage of the CLI child), medians of repeats: wall time is
meaningless on a shared machine.
"""
import json
import os
import resource
import statistics
import subprocess
import sys
import time

import numpy as np

import orbitank as ot

BUILD = sys.argv[1] if len(sys.argv) > 1 else "build"
SCENARIO = "step_response/multi_rate"


def per_call(fn, calls=20000, repeats=7):
    """Median CPU microseconds per call."""
    times = []
    for _ in range(repeats):
        t0 = time.process_time()
        for _ in range(calls):
            fn()
        times.append((time.process_time() - t0) / calls * 1e6)
    return statistics.median(times)


def cpp_benchmarks():
    exe = os.path.join(BUILD, "benchmarks", "bench_dynamics")
    out = subprocess.run([exe, "--benchmark_filter=BM_Orbitank_(MassMatrix|Bias|ForwardDynamics"
                          "|FkTcpJacobian)$", "--benchmark_format=json",
                          "--benchmark_repetitions=5", "--benchmark_report_aggregates_only=true"],
                         check=True, capture_output=True, text=True).stdout
    res = {}
    for b in json.loads(out)["benchmarks"]:
        if b["name"].endswith("_median"):
            res[b["name"].replace("_median", "")] = b["cpu_time"] / 1000.0  # ns -> us
    return res


def bound_calls():
    robot = ot.builtin_robot()
    m = robot.model
    d = ot.Data(m)
    rng = np.random.default_rng(0)
    q = robot.home_configuration()
    q[7:] += rng.uniform(-0.3, 0.3, 7)
    v, tau = rng.uniform(-0.5, 0.5, m.nv), rng.uniform(-1, 1, m.nv)
    tcp = m.tcp_frame

    def fk_jac():
        ot.forward_kinematics(m, d, q)
        return ot.frame_jacobian(m, d, tcp)
    return {
        "BM_Orbitank_MassMatrix": ("crba(model, data, q)", per_call(lambda: ot.crba(m, d, q))),
        "BM_Orbitank_Bias": ("nonlinear_effects(model, data, q, v)",
                             per_call(lambda: ot.nonlinear_effects(m, d, q, v))),
        "BM_Orbitank_ForwardDynamics": ("forward_dynamics(model, data, q, v, tau)",
                                        per_call(lambda: ot.forward_dynamics(m, d, q, v, tau))),
        "BM_Orbitank_FkTcpJacobian": ("forward_kinematics + frame_jacobian (2 calls)",
                                      per_call(fk_jac)),
    }


def step_loop(seconds=1.0, repeats=5):
    """CPU time of a Python loop sense -> update -> step per simulated second."""
    robot = ot.builtin_robot()
    results = []
    for _ in range(repeats):
        plant = ot.Plant(robot)
        cascade = ot.ControlCascade(robot)
        cascade.set_cartesian_reference(plant.tcp_pose())
        m = ot.Measurement(robot.njoints)
        ticks = round(seconds / plant.control_dt)
        t0 = time.process_time()
        for _ in range(ticks):
            plant.sense(m)
            plant.step(cascade.update(m))
        results.append((time.process_time() - t0) / seconds)
    return statistics.median(results)


def batch_and_cli(repeats=3):
    s = ot.scenario(SCENARIO)
    cli, batch, scen = [], [], []
    exe = os.path.join(BUILD, "apps", "orbitank")
    path = "/tmp/orbitank_bench_scenario.yaml"
    with open(path, "w") as f:
        f.write(s.to_yaml())  # the resolved single run
    for _ in range(repeats):
        r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
        subprocess.run([exe, "run", path, "-o", "/tmp/orbitank_bench_cli", "--no-plots", "-q"],
                       check=True, capture_output=True)
        r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
        cli.append(r1.ru_utime + r1.ru_stime - r0.ru_utime - r0.ru_stime)
        setup = ot.ScenarioSetup(s)
        ticks = round(s.duration / setup.plant.control_dt) + 1
        t0 = time.process_time()
        ref = np.array([setup.trajectory.evaluate(k * setup.plant.control_dt)
                        for k in range(ticks)])
        setup.plant.run(ticks, setup.controller, reference=ref)
        batch.append(time.process_time() - t0)
        t0 = time.process_time()
        ot.run_scenario(s)
        scen.append(time.process_time() - t0)
    return statistics.median(cli), statistics.median(batch), statistics.median(scen), s.duration


def main():
    cpp = cpp_benchmarks()
    print("| call | C++ (Google Benchmark) | Python | overhead |")
    print("|---|---|---|---|")
    for name, (label, py) in bound_calls().items():
        print(f"| `{label}` | {cpp[name]:.2f} us | {py:.2f} us | {py - cpp[name]:+.2f} us |")
    per_s = step_loop()
    print(f"\nPython step loop: {per_s:.3f} CPU s per simulated s = {1 / per_s:.1f}x real time")
    cli, batch, scen, dur = batch_and_cli()
    print(f"\n{SCENARIO} ({dur:g} s simulated): CLI {cli:.3f} CPU s, Plant.run {batch:.3f} CPU s "
          f"({100 * (batch / cli - 1):+.0f} %), run_scenario {scen:.3f} CPU s "
          f"({100 * (scen / cli - 1):+.0f} %)")


if __name__ == "__main__":
    main()
