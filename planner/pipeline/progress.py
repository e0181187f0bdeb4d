"""The compile's stages and their progress (callbacks `progress(stage, fraction)`)."""

from __future__ import annotations

from typing import Callable

Progress = Callable[[str, float], None]

#: The stages `compile_ride` reports to its progress callback (plus "export" by the shells).
STAGES = ("segments", "timing", "sampling", "tensions", "verification", "export", "done")


def overall_progress(stage: str, fraction: float) -> float:
    """A stage and the fraction done within it → the fraction of the whole compile, 0..1."""
    i = STAGES.index(stage) if stage in STAGES else 0
    return min(1.0, (i + min(max(fraction, 0.0), 1.0)) / (len(STAGES) - 1))


def _noop(stage: str, fraction: float) -> None:
    pass
