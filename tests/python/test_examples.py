"""The Python examples (examples/python/) run headless (matplotlib's Agg backend) and succeed."""
import os
import subprocess
import sys

from conftest import SOURCE_DIR

EXAMPLES = os.path.join(SOURCE_DIR, "examples", "python")


def run(script, *args):
    env = dict(os.environ, MPLBACKEND="Agg")
    return subprocess.run([sys.executable, os.path.join(EXAMPLES, script), *args], env=env,
                          capture_output=True, text=True, timeout=600)


def test_dynamics_against_finite_differences():
    r = run("dynamics_finite_differences.py")
    assert r.returncode == 0, r.stdout + r.stderr
    lines = r.stdout.strip().splitlines()
    assert len(lines) == 6 and all(line.startswith("ok ") for line in lines), r.stdout


def test_paper_figures(tmp_path):
    r = run("paper_figures.py", str(tmp_path))
    assert r.returncode == 0, r.stdout + r.stderr
    for png in ("fig3_step_response.png", "fig5_translation_errors.png"):
        path = tmp_path / png
        assert path.exists() and path.stat().st_size > 10000, png
        assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "Fig. 3: overshoot" in r.stdout and "point_to_point/position: max" in r.stdout


def test_the_type_stubs_name_every_public_function_and_class():
    import re

    import orbitank._orbitank as ext
    stub = open(os.path.join(SOURCE_DIR, "python", "orbitank", "_orbitank.pyi")).read()
    declared = set(re.findall(r"^(?:def|class) (\w+)", stub, re.M))
    public = {n for n in dir(ext) if not n.startswith("_")}
    assert declared - {"Array", "ArrayLike", "Frame", "Reference", "Params"} == public
    for name in public:  # and every one has a docstring (with its signature from pybind11)
        assert getattr(ext, name).__doc__, name
