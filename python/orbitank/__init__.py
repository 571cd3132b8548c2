"""orbitank from Python: the robot, the rigid-body algorithms, the plant, the control cascade
and the scenario runner of the C++ library, with numpy arrays (float64) in and out.

Conventions (docs/notation.md): floating base q = [p_WB (3), quaternion x y z w (4), joints (n)],
v = [v_B, omega_B in base axes (6), joint rates (n)]; fixed base q = joints. Spatial 6-vectors
are [linear; angular]. Poses are 4x4 homogeneous matrices. Guide: docs/python.md.
"""
from ._orbitank import *  # noqa: F401,F403
from ._orbitank import ConfigError
from .scenarios import (CampaignResult, ScenarioResult, read_timeseries,  # noqa: F401
                        run_campaign, run_scenario, run_scenarios)

ConfigError.__module__ = "orbitank"

__all__ = [name for name in dir() if not name.startswith("_")]
