"""The paper's Fig. 3 (step response of the Cartesian impedance controller) and the
point-to-point translation errors (Figs. 4, 5) from Python, with matplotlib.

    PYTHONPATH=build/python python3 examples/python/paper_figures.py [OUT_DIR]

Runs the built-in scenarios step_response (variant multi_rate) and point_to_point (impedance
and position mode, on two threads) exactly as `orbitank run` does, plots them and prints the
figures docs/results.md compares with the paper.
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")  # headless
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import orbitank as ot  # noqa: E402


def fig3(out_dir):
    r = ot.run_scenario("step_response/multi_rate")
    ts, m = r.timeseries, r.metrics
    fig, ax = plt.subplots(figsize=(7, 3.5))
    ax.plot(ts["t"], 100 * ts["p_des_rel_x"], "k--", label="desired x")
    ax.plot(ts["t"], 100 * ts["p_rel_x"], label="actual x")
    ax.set(xlabel="t [s]", ylabel="TCP x - x(0) [cm]",
           title=f"Fig. 3: 5 cm step, overshoot {100 * m['overshoot']:.1f} %, "
                 f"2 % settling {m['settling_time']:.2f} s")
    ax.grid(True)
    ax.legend()
    path = os.path.join(out_dir, "fig3_step_response.png")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    print(f"Fig. 3: overshoot {100 * m['overshoot']:.1f} %, settling {m['settling_time']:.2f} s, "
          f"passed {r.passed} -> {path}")
    return r


def fig5(out_dir):
    runs = ot.run_scenarios(["point_to_point/impedance", "point_to_point/position"], jobs=2)
    fig, axes = plt.subplots(2, 1, figsize=(7, 5), sharex=True)
    for ax, r in zip(axes, runs):
        ts = r.timeseries
        for c in "xyz":
            ax.plot(ts["t"], 1000 * ts[f"e_p_{c}"], label=f"e_{c}")
        summary = (f"{r.name}: max {1000 * r.metrics['max_position_error']:.2f} mm, "
                   f"RMS {1000 * r.metrics['rms_position_error']:.2f} mm")
        ax.set(ylabel="error [mm]", title=summary)
        ax.grid(True)
        ax.legend(loc="upper right")
        print(f"{summary}, passed {r.passed}")
    axes[-1].set_xlabel("t [s]")
    path = os.path.join(out_dir, "fig5_translation_errors.png")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    print(f"-> {path}")
    return runs


def main():
    out_dir = sys.argv[1] if len(sys.argv) > 1 else "."
    os.makedirs(out_dir, exist_ok=True)
    step = fig3(out_dir)
    p2p = fig5(out_dir)
    ok = step.passed and all(r.passed for r in p2p) and np.isfinite(step.metrics["overshoot"])
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
