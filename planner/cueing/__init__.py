"""Vehicle motion cueing: telemetry from a driving or flight simulation → a ride the VSS can fly,
feasible by construction, with a cueing scorecard (README "Motion cueing")."""

from .telemetry import Telemetry, telemetry_from_csv
from .telemetry_mcap import telemetry_from_mcap

__all__ = ["Telemetry", "telemetry_from_csv", "telemetry_from_mcap"]
