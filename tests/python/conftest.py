"""Shared helpers of the Python binding tests: paths from ctest's environment and the C++
reference programs built next to the module."""
import json
import os
import subprocess

import numpy as np
import pytest

SOURCE_DIR = os.environ.get("ORBITANK_SOURCE_DIR",
                            os.path.join(os.path.dirname(__file__), "..", ".."))
URDF = os.path.join(SOURCE_DIR, "models", "caesar_like.urdf")


def fmt(x):
    x = np.atleast_1d(np.asarray(x, dtype=float))
    return ",".join(repr(float(e)) for e in x) if x.size else "-"


def reference_dynamics(spec, frame, q, v, a, tau, extra):
    """Every algorithm computed by the C++ API (tests/python/reference_dynamics.cpp)."""
    exe = os.environ.get("ORBITANK_REFERENCE_DYNAMICS")
    if not exe:
        pytest.skip("ORBITANK_REFERENCE_DYNAMICS not set (run through ctest)")
    out = subprocess.run([exe, spec, frame, fmt(q), fmt(v), fmt(a), fmt(tau), fmt(extra)],
                         check=True, capture_output=True, text=True).stdout
    return {k: np.array(val, dtype=float) for k, val in json.loads(out).items()}


def assert_same(actual, expected, tol=1e-12):
    """Equal to tol relative to the magnitude of the expected value (and at least tol)."""
    actual = np.asarray(actual)
    expected = np.asarray(expected).reshape(actual.shape)
    scale = max(1.0, float(np.max(np.abs(expected)))) if expected.size else 1.0
    np.testing.assert_allclose(actual, expected, rtol=0, atol=tol * scale)
