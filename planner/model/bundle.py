"""The one value at the layers' boundaries: a verified track with everything it was made from.

`planner.pipeline.compile_ride` returns it (inside `CompiledRide`), `planner.export` writes it
as MCAP and reads it back, `planner.verification.verify_bundle` checks it. Documents are the
JSON-able forms a track file carries (the keys of the rig and ride files, of `LimitsFile`).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Any

from .track import Track


@dataclass(frozen=True, eq=False)
class CueTrack:
    """A motion cue beside its track (`planner.cueing`), at the track's sample times, in the rider
    frame: the vehicle's specific force and angular velocity (the reference), the rider's (what
    the track delivers at the rider point), (K, 3) [m/s², rad/s]; the vehicle's attitude as
    quaternions (K, 4) [x y z w] or None; the method, its parameters and the scorecard (JSON-able)."""

    vehicle_f: Any
    vehicle_w: Any
    vehicle_q: Any
    rider_f: Any
    rider_w: Any
    method: str
    params: dict[str, Any]
    scorecard: dict[str, Any]


@dataclass(frozen=True, eq=False)
class TrackBundle:
    """track: the sampled track; rig_doc: the rig document it was planned for (a ride's
    tightened safety settings included); limits: the limits actually used (the keys of the
    rig file's `limits`); ride_doc and ride_sha256: the ride document and the hash of its
    canonical JSON; planning: the planning options used; verification: the verification
    report (empty until verified); cable_names: the cables' names in order; cue: a motion cue's
    reference and scorecard (cued rides only)."""

    track: Track
    rig_doc: dict[str, Any]
    limits: dict[str, Any]
    ride_doc: dict[str, Any]
    ride_sha256: str
    planning: dict[str, Any] = field(default_factory=dict)
    verification: dict[str, Any] = field(default_factory=dict)
    cable_names: tuple[str, ...] = ()
    cue: CueTrack | None = None

    @property
    def verified(self) -> bool:
        return bool(self.verification.get("ok"))

    def with_verification(self, report: dict[str, Any]) -> TrackBundle:
        return replace(self, verification=report)
