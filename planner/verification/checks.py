"""The verification report's checks: one `Check` per check, with worst value, limit, margin,
time and cable; a `CheckList` collects them for one part of the verification."""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any

import numpy as np


@dataclass(frozen=True)
class Check:
    """One check of the report. `ok` is False only for an enforced check that failed; `worst`
    is the worst value over the track (at `time_s`, on `cable` where it applies), `margin` how
    far it is inside `limit` (negative beyond it), `message` the line `vss verify` prints."""

    name: str
    ok: bool
    enforced: bool
    worst: float
    limit: float | None
    margin: float | None
    unit: str
    time_s: float | None
    cable: int | None
    message: str

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


class CheckList:
    """The checks of one part of the verification, on the track's time base `t`."""

    def __init__(self, t: np.ndarray):
        self.t = t
        self.items: list[Check] = []

    def add(self, name, worst, limit, unit, *, kind="max", k=None, cable=None, enforced=True, what="") -> None:
        """Add a check: `worst` against `limit` (kind "max": worst ≤ limit; "min": worst ≥
        limit; no limit: informative), at sample `k`, on `cable` (1-based); `what` names it."""
        worst = float(worst)
        limit = None if limit is None else float(limit)
        if limit is None:
            ok, margin = True, None
        elif kind == "max":
            ok, margin = worst <= limit, limit - worst
        else:
            ok, margin = worst >= limit, worst - limit
        ok = bool(ok and np.isfinite(worst))
        time_s = None if k is None else float(self.t[k])
        where = (f" on cable {cable}" if cable else "") + (f" at t = {time_s:.4f} s" if time_s is not None else "")
        cmp = "≤" if kind == "max" else "≥"
        msg = f"{what or name}: worst {worst:.6g} {unit}{where}" + ("" if limit is None else f" (limit {cmp} {limit:.6g} {unit})")
        self.items.append(Check(name=name, ok=ok if enforced else True, enforced=enforced, worst=worst, limit=limit,
                                margin=None if margin is None else float(margin), unit=unit, time_s=time_s, cable=cable,
                                message=msg if (ok or not enforced) else "FAILED " + msg))


def _argmax2(a: np.ndarray) -> tuple[int, int | None]:
    """Sample index and 1-based cable of the largest entry of (K,) or (K, n)."""
    if a.ndim == 1:
        return int(np.argmax(a)), None
    k, c = np.unravel_index(int(np.argmax(a)), a.shape)
    return int(k), int(c) + 1


def summary(report: dict[str, Any]) -> dict[str, Any]:
    """Compact JSON-able summary (for MCAP metadata)."""
    return {
        "ok": report["ok"],
        "samples": report["samples"],
        "duration_s": report["duration_s"],
        "checks": {c["name"]: {"ok": c["ok"], "worst": c["worst"], "limit": c["limit"], "margin": c["margin"]} for c in report["checks"]},
        "safe_stop": report.get("safe_stop"),
        "safety": report.get("safety"),
    }
