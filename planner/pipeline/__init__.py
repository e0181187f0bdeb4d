"""Layer 6, the pipeline: `compile_ride(ride)` is the single entry from a ride to a verified
track (segments, look-ahead, checks, sampling, verification). Export is a separate step."""

from .compile import CompiledRide, compile_ride
from .progress import STAGES, overall_progress

__all__ = ["STAGES", "CompiledRide", "compile_ride", "overall_progress"]
