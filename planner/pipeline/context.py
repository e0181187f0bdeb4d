"""The values every step of the segment build passes on: what it plans with (`Context`), where
it is (`Place`), and what it found (`Violation`, and the report of an `InfeasibleError`)."""

from __future__ import annotations

import functools
from dataclasses import dataclass
from typing import Any

from ..model.limits import Limits
from ..model.ride import Planning
from ..model.rig import Rig
from ..trajectory.rider import RiderLimits


@dataclass(frozen=True, eq=False)
class Context:
    """What every step of a compile shares: the rig (with the ride's limits and safety settings
    applied), those limits and the ride's planning options. Steps of the look-ahead are keyed by
    its identity: both passes share one. `slower`: (fingerprint, rung) pairs of the moves the
    compile plans again because the output rate did not resolve their samples: a planned move
    (by its path) from a later rung of `moves.RETRY_FRACTIONS`, a PTP move (by its
    `trajectory.ptp.ptp_key`) with a lower jerk; the rung is an argument of the move's step, so
    it is no part of `content_key`. `sample_period_s`: the output's sample spacing (1 / its
    rate; 0 where there is none), which the verifier measures the rider envelope's durations in
    (`checks._rider_violations`)."""

    rig: Rig
    limits: Limits
    opts: Planning
    slower: tuple[tuple[str, int], ...] = ()
    sample_period_s: float = 0.0

    def first_rung(self, planned_from) -> int:
        """The rung a move is planned at (0 unless in `slower`): a path, or a PTP move's key."""
        if not self.slower:
            return 0
        from ..base.cache import fingerprint

        return dict(self.slower).get(fingerprint(planned_from), 0)

    @property
    def tension_reference(self) -> float:
        """t_ref of the bounded distribution [N]: the ride's, or t_min + 10 % of the range."""
        t_ref = self.opts.tension_reference_N
        return self.limits.tension_min_N + 0.1 * (self.limits.tension_max_N - self.limits.tension_min_N) if t_ref is None else t_ref

    def content_key(self) -> str:
        """What the steps' results depend on (`planner.base.cache`): the rig (with the ride's
        limits and safety), the limits, the options and the sample period, by value (computed once)."""
        key = self.__dict__.get("_content_key")
        if key is None:
            from ..base.cache import fingerprint

            key = self.__dict__["_content_key"] = fingerprint(self.rig, self.limits, self.opts, self.sample_period_s)
        return key

    @functools.cached_property
    def rider(self) -> RiderLimits:
        """The rig's rider envelope (a ride's tightening included) as the timing plans it."""
        return RiderLimits.from_safety(self.rig.file.safety, self.rig.gravity)


@dataclass(frozen=True)
class Place:
    """Where a step of the build is, for reports and messages only (never an input of its
    result): the segment's index, its keyframes (indices into `ride.keyframes`), its start time
    on the ride [s] and, where it has one, what messages call it."""

    segment: int
    keyframes: tuple[int, ...]
    t_start: float = 0.0
    what: str = ""

    @property
    def first(self) -> int:
        return self.keyframes[0]

    @property
    def last(self) -> int:
        return self.keyframes[-1]

    def name(self) -> str:
        """'segment 3 (keyframes 2–5)', or with `what`: 'segment 3 (the transition to home)'."""
        span = f"keyframes[{self.first}]" if self.first == self.last else f"keyframes {self.first}–{self.last}"
        return f"segment {self.segment} ({self.what or span})"


@dataclass(frozen=True)
class Violation:
    """One limit a timed segment breaks: the constraint, the cable (1-based, or None), the
    worst value, the limit and the ride time of the worst value [s]."""

    constraint: str
    cable: int | None
    value: float
    limit: float
    time_s: float

    def to_dict(self) -> dict[str, Any]:
        return {"constraint": self.constraint, "cable": self.cable, "value": self.value, "limit": self.limit, "time_s": self.time_s}

    def __str__(self) -> str:
        """'cable_jerk_max_m_s3 cable 3: 61.200 vs limit 50.0 at t = 1.234 s'."""
        cable = f" cable {self.cable}" if self.cable else ""
        return f"{self.constraint}{cable}: {self.value:.3f} vs limit {self.limit} at t = {self.time_s:.3f} s"


def report(kind: str, **fields) -> dict[str, Any]:
    """The JSON report of an `InfeasibleError`: its kind and the fields naming the offender
    (segment, keyframe, cable, constraint, value, limit, time, ...)."""
    return {"kind": kind, **fields}
