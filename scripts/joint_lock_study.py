#!/usr/bin/env python3
"""Joint-lock study (issue 12, docs/results.md#joint-lock-study): each joint of the built-in
robot locked at mid-path of point_to_point (t = 3.0 s, the scenario faults/lock3_*), in
impedance and position mode. Prints a Markdown table from each run's summary.json and full log.

    python3 scripts/joint_lock_study.py [--cli build/apps/orbitank] [--out out/joint_lock_study]

Columns: when the supervisor reported the drive failed, max |p - p_d| after the lock and at the
end, the largest per-tick change of any healthy joint's command u and of any joint rate dq
within 0.5 s of the lock (against the same window before it), the base rotation, and whether
the task was kept ("kept": the run completed, no safe hold, final error < 1 mm), the share of
control ticks after the lock with the singularity-robust inversion active (status bit
kControlSingular) or a limit active (kControlSaturated), and, where the Python module is
importable (PYTHONPATH=build/python), the smallest singular value of the TCP Jacobian without
the locked joint's column at the lock (world axes, [m/rad; rad/rad]).
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys

T_LOCK = 3.0
WINDOW = 0.5


def run(cli, out, joint, mode):
    variant = f"lock3_{mode}"
    fault = f"faults=[{{kind: lock, joint: {joint}, start: {T_LOCK}}}]"
    folder = os.path.join(out, f"joint{joint}_{mode}")
    cmd = [cli, "run", f"faults/{variant}", "--set", fault, "--full-log", "--no-plots", "-q",
           "-j", "1", "-o", folder]
    subprocess.run(cmd, check=False, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return os.path.join(folder, "faults", variant)


def analyse(path, joint):
    with open(os.path.join(path, "summary.json")) as f:
        summary = json.load(f)
    m = summary["metrics"]
    with open(os.path.join(path, "timeseries.csv")) as f:
        reader = csv.reader(f)
        head = next(reader)
        col = {k: i for i, k in enumerate(head)}
        rows = [[float(x) for x in r] for r in reader]
    n = sum(1 for k in head if k.startswith("u_"))
    u = [col[f"u_{j}"] for j in range(1, n + 1) if j != joint]
    dq = [col[f"dq_{j}"] for j in range(1, n + 1)]
    t_fail = hold = q_lock = None
    singular = saturated = after_ticks = 0
    e_after = 0.0
    du = {True: 0.0, False: 0.0}  # after / before the lock
    ddq = {True: 0.0, False: 0.0}
    finite = True
    for k, r in enumerate(rows):
        t = r[0]
        finite = finite and all(math.isfinite(v) for v in r)
        if t_fail is None and int(r[col["failed_drives"]]) & (1 << (joint - 1)):
            t_fail = t
        if hold is None and r[col["supervisor_state"]] == 2:
            hold = t
        if q_lock is None and t >= T_LOCK:
            q_lock = [r[col[k]] for k in BASE_POSE] + [r[col[f"q_{j}"]] for j in range(1, n + 1)]
        if t >= T_LOCK:
            e_after = max(e_after, r[col["e_p_norm"]])
            status = int(r[col["control_status"]])
            after_ticks += 1
            singular += bool(status & 2)
            saturated += bool(status & 1)
        if k == 0 or abs(t - T_LOCK) > WINDOW:
            continue
        after = t >= T_LOCK
        p = rows[k - 1]
        du[after] = max(du[after], max(abs(r[i] - p[i]) for i in u))
        ddq[after] = max(ddq[after], max(abs(r[i] - p[i]) for i in dq))
    final = m["final_position_error"]
    kept = summary["status"] == "completed" and hold is None and final < 1e-3 and finite
    return {
        "detected": "-" if t_fail is None else f"{t_fail - T_LOCK:.3f} s",
        "e_after": e_after * 1e3, "final": final * 1e3,
        "du": du[True], "du_before": du[False], "ddq": ddq[True], "ddq_before": ddq[False],
        "base": math.degrees(m["base_attitude_drift"]),
        "kept": "yes" if kept else ("hold" if hold is not None else "no"),
        "singular": 100.0 * singular / max(1, after_ticks),
        "saturated": 100.0 * saturated / max(1, after_ticks),
        "sigma_min": sigma_min_without(q_lock, joint),
    }


BASE_POSE = ["base_p_x", "base_p_y", "base_p_z", "base_quat_x", "base_quat_y", "base_quat_z",
             "base_quat_w"]


def sigma_min_without(q, joint):
    """Smallest singular value of the TCP Jacobian's joint columns without `joint` (1-based)."""
    try:
        import numpy as np
        import orbitank as ot
    except ImportError:
        return None
    robot = ot.builtin_robot()
    data = ot.Data(robot.model)
    ot.forward_kinematics(robot.model, data, np.array(q))
    jac = ot.frame_jacobian(robot.model, data, "tcp")[:, 6:]
    return float(np.linalg.svd(np.delete(jac, joint - 1, axis=1), compute_uv=False)[-1])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--cli", default="build/apps/orbitank")
    ap.add_argument("--out", default="out/joint_lock_study")
    args = ap.parse_args()
    print("| mode | locked joint | detected after | max \\|e_p\\| after | final \\|e_p\\| "
          "| max du/tick healthy (before) [Nm] | max d(dq)/tick (before) [rad/s] "
          "| base rotation | task kept | singular / saturated after | sigma_min(J without it) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for mode in ("impedance", "position"):
        for joint in range(1, 8):
            r = analyse(run(args.cli, args.out, joint, mode), joint)
            print(f"| {mode} | {joint} | {r['detected']} | {r['e_after']:.2f} mm "
                  f"| {r['final']:.3f} mm | {r['du']:.2f} ({r['du_before']:.2f}) "
                  f"| {r['ddq']:.4f} ({r['ddq_before']:.4f}) | {r['base']:.3f} deg "
                  f"| {r['kept']} | {r['singular']:.0f} % / {r['saturated']:.0f} % "
                  f"| {'-' if r['sigma_min'] is None else format(r['sigma_min'], '.4f')} |")
            sys.stdout.flush()


if __name__ == "__main__":
    main()
