"""The rigid-body algorithms against numpy finite differences, on the built-in floating robot:

    PYTHONPATH=build/python python3 examples/python/dynamics_finite_differences.py

- the TCP Jacobian: d(pose)/dv by central differences along integrate(q, eps e_i);
- Jdot v: the time derivative of J(q(t)) v along the motion, by central differences;
- the mass matrix: M = d(rnea)/da (rnea is affine in a);
- forward dynamics inverts rnea: rnea(q, v, forward_dynamics(q, v, tau)) = tau;
- the reduced inertia M_sigma of (22): the joint-space kinetic energy at zero momentum.
Prints each error and exits 1 if one is above its tolerance.
"""
import sys

import numpy as np

import orbitank as ot


def pose_error(X1, X0):
    """[p1 - p0; rotation vector of R1 R0^T] (world axes)."""
    dR = X1[:3, :3] @ X0[:3, :3].T
    angle = np.arccos(np.clip((np.trace(dR) - 1) / 2, -1, 1))
    w = np.array([dR[2, 1] - dR[1, 2], dR[0, 2] - dR[2, 0], dR[1, 0] - dR[0, 1]])
    w = w * (angle / (2 * np.sin(angle))) if angle > 1e-12 else w / 2
    return np.r_[X1[:3, 3] - X0[:3, 3], w]


def main():
    robot = ot.builtin_robot("floating")
    model = robot.model
    data = ot.Data(model)
    rng = np.random.default_rng(1)
    q = robot.home_configuration()
    q[model.joint_q_offset:] += rng.uniform(-0.3, 0.3, model.njoints)
    v = rng.uniform(-0.5, 0.5, model.nv)
    checks = []

    ot.forward_kinematics(model, data, q)
    J = ot.frame_jacobian(model, data, "tcp")
    eps = 1e-6
    J_fd = np.zeros_like(J)
    for i in range(model.nv):
        dv = np.zeros(model.nv)
        dv[i] = eps
        ot.forward_kinematics(model, data, ot.integrate(model, q, dv))
        Xp = ot.frame_pose(model, data, "tcp")
        ot.forward_kinematics(model, data, ot.integrate(model, q, -dv))
        Xm = ot.frame_pose(model, data, "tcp")
        J_fd[:, i] = pose_error(Xp, Xm) / (2 * eps)
    checks.append(("frame_jacobian vs d(pose)/dv", np.abs(J - J_fd).max(), 1e-7))

    ot.forward_kinematics(model, data, q, v)
    jdv = ot.frame_jdot_v(model, data, "tcp")
    h = 1e-6

    def twist(t):
        qt = ot.integrate(model, q, t * v)
        ot.forward_kinematics(model, data, qt)
        return ot.frame_jacobian(model, data, "tcp") @ v
    # classical acceleration for ddq = 0: d/dt (J v) along q(t) = q (+) t v
    jdv_fd = (twist(h) - twist(-h)) / (2 * h)
    checks.append(("frame_jdot_v vs d(J v)/dt", np.abs(jdv - jdv_fd).max(), 1e-6))

    M = ot.crba(model, data, q)
    b = ot.rnea(model, data, q, v, np.zeros(model.nv))
    M_fd = np.column_stack([ot.rnea(model, data, q, v, e) - b for e in np.eye(model.nv)])
    checks.append(("crba vs d(rnea)/da", np.abs(M - M_fd).max(), 1e-9))

    tau = rng.uniform(-5, 5, model.nv)
    a = ot.forward_dynamics(model, data, q, v, tau)
    err = np.abs(ot.rnea(model, data, q, v, a) - tau).max()
    checks.append(("rnea(forward_dynamics(tau)) - tau", err, 1e-9))

    ot.forward_kinematics(model, data, q)
    ot.crba(model, data, q)
    M_sigma, J_gen, _ = ot.compute_reduced_dynamics(model, data, "tcp")
    dq = rng.uniform(-0.5, 0.5, model.njoints)
    Mb, Mc = M[:6, :6], M[:6, 6:]
    v_zero = np.r_[-np.linalg.solve(Mb, Mc @ dq), dq]  # base twist for zero momentum
    ke = ot.compute_momentum_and_energy(model, data, q, v_zero)["kinetic_energy"]
    checks.append(("0.5 dq^T M_sigma dq vs kinetic energy",
                   abs(0.5 * dq @ M_sigma @ dq - ke), 1e-9))
    ot.forward_kinematics(model, data, q)
    twist_tcp = ot.frame_jacobian(model, data, "tcp") @ v_zero
    checks.append(("J_gen dq vs TCP twist at zero momentum",
                   np.abs(J_gen @ dq - twist_tcp).max(), 1e-9))

    failed = False
    for name, err, tol in checks:
        ok = err <= tol
        failed |= not ok
        print(f"{'ok  ' if ok else 'FAIL'} {name}: {err:.2e} (tolerance {tol:.0e})")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
