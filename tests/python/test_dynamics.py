"""Model/Data and the rigid-body algorithms from Python: each bound function against the C++
call on the same inputs (1e-12), shapes, dtypes, views and errors."""
import numpy as np
import pytest

import orbitank as ot
from conftest import URDF, assert_same, reference_dynamics

MODELS = {
    "builtin-floating": lambda: ot.builtin_robot("floating").model,
    "builtin-fixed": lambda: ot.builtin_robot("fixed").model,
    "urdf-floating": lambda: ot.load_urdf_model(URDF, "floating"),
    "urdf-fixed": lambda: ot.load_urdf_model(URDF, "fixed"),
}


def random_state(model, rng):
    q = model.neutral()
    o = model.joint_q_offset
    if model.floating:
        q[:3] = rng.uniform(-1, 1, 3)
        quat = rng.normal(size=4)
        q[3:7] = quat / np.linalg.norm(quat)
    q[o:] = rng.uniform(-1.5, 1.5, model.njoints)
    v, a, tau = (rng.uniform(-1, 1, model.nv) for _ in range(3))
    extra = rng.uniform(0.1, 2.0, model.njoints)
    return q, v, a, tau, extra


@pytest.mark.parametrize("name", list(MODELS))
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_every_algorithm_matches_cpp(name, seed):
    model = MODELS[name]()
    data = ot.Data(model)
    frame = "tcp" if name.startswith("builtin") else "iiwa_link_7"
    q, v, a, tau, extra = random_state(model, np.random.default_rng(seed))
    spec = name if name.startswith("builtin") else name + ":" + URDF
    ref = reference_dynamics(spec, frame, q, v, a, tau, extra)

    ot.forward_kinematics(model, data, q, v)
    assert_same(ot.frame_pose(model, data, frame), ref["frame_pose"])
    assert_same(ot.frame_pose(model, data, model.frame_index(frame)), ref["frame_pose"])
    assert_same(ot.body_pose(model, data, model.nbodies - 1), ref["body_pose_last"])
    assert_same(data.X_WB[-1], ref["body_pose_last"])
    assert_same(data.V_B, ref["V_B"])
    assert_same(ot.frame_jacobian(model, data, frame), ref["J_world"])
    assert_same(ot.frame_jacobian(model, data, frame, "local"), ref["J_local"])
    assert_same(ot.frame_jdot_v(model, data, frame), ref["jdotv_world"])
    assert_same(ot.frame_jdot_v(model, data, frame, "local"), ref["jdotv_local"])
    assert_same(ot.crba(model, data, q), ref["M"])
    assert_same(data.M, ref["M"])
    assert_same(ot.nonlinear_effects(model, data, q, v), ref["nle"])
    assert_same(ot.rnea(model, data, q, v, a), ref["rnea"])
    assert_same(ot.forward_dynamics(model, data, q, v, tau), ref["fd"])
    assert_same(ot.forward_dynamics_crba(model, data, q, v, tau), ref["fd_crba"])
    mom = ot.compute_momentum_and_energy(model, data, q, v)
    assert_same(mom["h_W"], ref["h_W"])
    assert_same(mom["com_W"], ref["com_W"])
    assert_same([mom["mass_total"], mom["kinetic_energy"]], ref["energy"])
    assert_same(data.h_W, ref["h_W"])
    ot.forward_kinematics(model, data, q)
    ot.crba(model, data, q)
    M_sigma, J_gen, Lambda = ot.compute_reduced_dynamics(model, data, frame, extra)
    assert_same(M_sigma, ref["M_sigma"])
    assert_same(J_gen, ref["J_gen"])
    assert_same(Lambda, ref["Lambda_sigma"], tol=1e-12)
    assert_same(data.Lambda_sigma, ref["Lambda_sigma"])
    q1 = ot.integrate(model, q, v)
    assert_same(q1, ref["integrate"])
    assert_same(ot.difference(model, q, q1), ref["difference"])
    qs = q.copy()
    if model.floating:
        qs[:7] *= 1.5
    assert_same(ot.normalize_configuration(model, qs), ref["normalized"])


def test_shapes_dtypes_and_order():
    robot = ot.builtin_robot()
    m = robot.model
    d = ot.Data(m)
    q, v, a, tau, extra = random_state(m, np.random.default_rng(5))
    n, nv = m.njoints, m.nv
    ot.forward_kinematics(m, d, q, v)
    ot.crba(m, d, q)
    shapes = {
        "frame_pose": (ot.frame_pose(m, d, "tcp"), (4, 4)),
        "frame_jacobian": (ot.frame_jacobian(m, d, "tcp"), (6, nv)),
        "frame_jdot_v": (ot.frame_jdot_v(m, d, "tcp"), (6,)),
        "crba": (ot.crba(m, d, q), (nv, nv)),
        "nle": (ot.nonlinear_effects(m, d, q, v), (nv,)),
        "rnea": (ot.rnea(m, d, q, v, a), (nv,)),
        "fd": (ot.forward_dynamics(m, d, q, v, tau), (nv,)),
        "integrate": (ot.integrate(m, q, v), (m.nq,)),
        "difference": (ot.difference(m, q, q), (nv,)),
        "X_WB": (d.X_WB, (m.nbodies, 4, 4)),
        "X_WF": (d.X_WF, (len(m.frame_names), 4, 4)),
        "V_B": (d.V_B, (m.nbodies, 6)),
        "M": (d.M, (nv, nv)),
    }
    reduced = ot.compute_reduced_dynamics(m, d, "tcp")
    shapes.update({"M_sigma": (reduced[0], (n, n)), "J_gen": (reduced[1], (6, n)),
                   "Lambda_sigma": (reduced[2], (6, 6))})
    for name, (arr, shape) in shapes.items():
        assert isinstance(arr, np.ndarray), name
        assert arr.dtype == np.float64, name
        assert arr.shape == shape, name
        if arr.ndim == 2 and name not in ("M",):  # results are C-ordered; views keep Eigen's
            assert arr.flags["C_CONTIGUOUS"], name
    # Inputs: lists, int arrays and non-contiguous slices are accepted (converted).
    ot.crba(m, d, list(q))
    wide = np.zeros((2, m.nq))
    wide[0] = q
    assert_same(ot.crba(m, d, wide[0, :]), ot.crba(m, d, q))
    assert_same(ot.crba(m, d, np.repeat(q, 2)[::2]), ot.crba(m, d, q))


def test_data_views_are_read_only_and_keep_data_alive():
    m = ot.builtin_robot().model
    d = ot.Data(m)
    q0 = m.neutral()
    M = d.M
    ot.crba(m, d, q0)
    first = M.copy()
    assert not M.flags["WRITEABLE"]
    with pytest.raises(ValueError):
        M[0, 0] = 1.0
    q1 = q0.copy()
    q1[7:] = 0.7
    ot.crba(m, d, q1)
    assert not np.array_equal(M, first)  # a view: the next call overwrites it
    del d
    assert np.isfinite(M).all()  # the view keeps the Data alive


def test_bad_inputs_raise_value_errors():
    m = ot.builtin_robot().model
    d = ot.Data(m)
    q = m.neutral()
    with pytest.raises(ValueError, match=r"q: expected 14 values, got 13"):
        ot.crba(m, d, q[:-1])
    with pytest.raises(ValueError, match=r"v: expected 13 values, got 14"):
        ot.nonlinear_effects(m, d, q, np.zeros(14))
    with pytest.raises(ValueError, match=r"unknown frame 'nope' \(known: .*tcp"):
        ot.frame_jacobian(m, d, "nope")
    with pytest.raises(ValueError, match="out of range"):
        ot.frame_pose(m, d, 99)
    with pytest.raises(ValueError, match="reference: expected 'world' or 'local'"):
        ot.frame_jacobian(m, d, "tcp", "body")
    with pytest.raises(ValueError, match="not made for this model"):
        ot.crba(ot.builtin_robot("fixed").model, d, np.zeros(7))
    with pytest.raises(ValueError, match="base: expected one of floating, fixed"):
        ot.builtin_robot("flying")


def test_config_errors_are_value_errors_with_the_cpp_message(tmp_path):
    assert issubclass(ot.ConfigError, ValueError)
    bad = tmp_path / "bad.urdf"
    bad.write_text("<robot name='x'><link name='a'/><joint name='j' type='revolute'>")
    with pytest.raises(ot.ConfigError) as e:
        ot.load_urdf_model(str(bad))
    assert str(e.value).startswith(str(bad) + ":") and "malformed XML" in str(e.value)
    with pytest.raises(ot.ConfigError, match=r"^missing\.urdf: cannot open"):
        ot.load_robot("missing.urdf", "missing.yaml")


def test_reprs_and_model_fields():
    robot = ot.builtin_robot()
    assert repr(robot) == "<orbitank.Robot 'caesar_like' floating base, 7 joints, tcp 'tcp'>"
    assert "nq=14 nv=13 njoints=7" in repr(robot.model)
    assert repr(ot.Data(robot.model)) == "<orbitank.Data nv=13 nbodies=8>"
    m = robot.model
    assert m.base == "floating" and m.floating and m.nq == 14 and m.nv == 13
    assert m.frame_names[m.tcp_frame] == "tcp"
    assert robot.q_home.shape == (7,) and robot.stiffness().shape == (7,)
    fixed = ot.to_fixed_base(robot, [0.0, 0.0, -9.81])
    assert fixed.model.base == "fixed" and list(fixed.model.gravity) == [0.0, 0.0, -9.81]
