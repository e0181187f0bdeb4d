"""Vehicle motion cueing: telemetry from a driving or flight simulation → a ride the VSS can fly,
feasible by construction, with a cueing scorecard (README "Motion cueing")."""

from .cue import CueOptions, CueResult, cue_ride
from .telemetry import Telemetry, telemetry_from_csv
from .telemetry_mcap import telemetry_from_mcap
from .washout import WashoutParams, washout

__all__ = ["CueOptions", "CueResult", "Telemetry", "WashoutParams", "cue_ride", "telemetry_from_csv", "telemetry_from_mcap", "washout"]
