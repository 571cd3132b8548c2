"""Running scenarios and campaigns: results with their metrics and time series as numpy arrays
(``pandas.DataFrame(result.timeseries)`` takes them as they are)."""
import json
import os
import shutil
import tempfile
from dataclasses import dataclass, field

import numpy as np

from . import _orbitank


@dataclass
class ScenarioResult:
    """One run: what ``orbitank run`` writes, in memory. ``metrics`` at full precision (the
    summary's JSON has 9 digits), ``timeseries`` the CSV's columns (docs/scenarios.md) and
    ``units`` the unit of each column (timeseries_units.csv)."""
    name: str
    status: str
    message: str
    passed: bool
    verdict: str = ""  # "PASS", "FAIL", "UNSTABLE (expected)", "diverged", ...
    metrics: dict = field(default_factory=dict)
    checks: list = field(default_factory=list)
    summary: dict = field(default_factory=dict)
    timeseries: dict = field(default_factory=dict)
    units: dict = field(default_factory=dict)
    warnings: list = field(default_factory=list)
    out_dir: str = ""
    wall_time: float = 0.0

    def __repr__(self):
        return (f"<orbitank.ScenarioResult '{self.name}' {self.status} {self.verdict}, "
                f"{len(self.metrics)} metrics, {len(self.timeseries)} signals>")


def read_timeseries(csv_path):
    """A run's timeseries.csv as {column: float64 array}."""
    with open(csv_path) as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(csv_path, delimiter=",", skiprows=1, ndmin=2)
    return {name: np.ascontiguousarray(data[:, i]) for i, name in enumerate(header)}


def read_units(csv_path):
    """{column: unit} from the units sidecar next to a run's timeseries.csv ({} if absent)."""
    path = os.path.join(os.path.dirname(csv_path), "timeseries_units.csv")
    if not os.path.exists(path):
        return {}
    with open(path) as f:
        rows = [line.rstrip("\n").split(",", 1) for line in f.readlines()[1:]]
    return {name: unit for name, unit in rows}


def _result(raw, keep_dir):
    r = ScenarioResult(name=raw["name"], status=raw["status"], message=raw["message"],
                       passed=raw["passed"], verdict=raw["verdict"])
    if raw["status"] == "error":
        return r
    r.metrics, r.checks, r.warnings = raw["metrics"], raw["checks"], list(raw["warnings"])
    r.summary = json.loads(raw["summary_json"])
    r.timeseries = read_timeseries(raw["csv_path"])
    r.units = read_units(raw["csv_path"])
    r.wall_time = raw["wall_time"]
    r.out_dir = raw["out_dir"] if keep_dir else ""
    return r


def run_scenarios(scenarios, out_dir=None, jobs=0):
    """Runs several scenarios (Scenario, dict, built-in name or YAML path each) on `jobs`
    threads (0: all cores) with the GIL released, as ``orbitank run`` does. With out_dir each
    run's files stay in out_dir/<i>_<name>/, else in a temporary folder removed afterwards. A
    scenario that cannot run gives status 'error' and its message; the others still run."""
    items = []
    for s in scenarios:
        try:
            items.append(s if isinstance(s, _orbitank.Scenario) else _orbitank.scenario(s))
        except _orbitank.ConfigError as e:
            items.append(e)
    valid = [s for s in items if isinstance(s, _orbitank.Scenario)]
    root = out_dir or tempfile.mkdtemp(prefix="orbitank_")
    dirs = [os.path.join(root, f"{i}_{s.full_name.replace('/', '_')}")
            for i, s in enumerate(valid)]
    try:
        raws = iter(_orbitank._run_scenarios(valid, dirs, jobs))
        return [_result(next(raws), out_dir is not None) if isinstance(s, _orbitank.Scenario)
                else ScenarioResult(name="", status="error", message=str(s), passed=False,
                                    verdict="error")
                for s in items]
    finally:
        if out_dir is None:
            shutil.rmtree(root, ignore_errors=True)


def run_scenario(scenario, out_dir=None, sets=None):
    """Runs one scenario (a Scenario, a dict of scenario keys, a built-in name or a YAML path;
    'name/variant' picks a variant; sets: 'key=value' overrides) and returns its
    ScenarioResult. Raises ConfigError when the scenario cannot run."""
    s = _orbitank.scenario(scenario, sets or [])
    r = run_scenarios([s], out_dir, 1)[0]
    if r.status == "error":
        raise _orbitank.ConfigError(r.message)
    return r


@dataclass
class CampaignResult:
    """A campaign's run table (columns: numbers as float64 arrays, text as lists), its summary
    (summary.json) and the folder holding runs.csv, the kept runs and the campaign page."""
    table: dict
    summary: dict
    out_dir: str
    warnings: list
    executed: int
    wall: float

    def __repr__(self):
        return (f"<orbitank.CampaignResult {len(self.table.get('id', []))} runs, "
                f"{self.executed} executed, in {self.out_dir!r}>")


def _numbers(texts):
    """A column of YAML values as float64 when every one is a number, else the texts."""
    try:
        return np.array([float(t) for t in texts])
    except ValueError:
        return texts


def run_campaign(spec, out_dir, jobs=0, sets=None):
    """Runs a campaign (a built-in name, a spec file or a dict of spec keys; docs/campaigns.md)
    into out_dir (a run log there is continued) on `jobs` threads with the GIL released."""
    raw = _orbitank._run_campaign(spec, out_dir, jobs, sets or [])
    table = {k: _numbers(v) if k.startswith("param.") else v for k, v in raw["table"].items()}
    return CampaignResult(table=table, summary=json.loads(raw["summary_json"]),
                          out_dir=raw["out_dir"], warnings=list(raw["warnings"]),
                          executed=raw["executed"], wall=raw["wall"])
