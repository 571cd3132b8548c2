from ._orbitank import *  # noqa: F401,F403
from .scenarios import (CampaignResult, ScenarioResult, read_timeseries, run_campaign,
                        run_scenario, run_scenarios)
