"""Helpers shared by the routers: rig resolution, ride validation against service limits."""

from __future__ import annotations

from pydantic import ValidationError
from sqlalchemy import or_, select
from sqlalchemy.orm import Session

from planner.base.errors import format_pydantic_errors
from planner.model.ride import Keyframe, RideFile, SineMotion
from planner.rigs.loading import BUILTIN_RIGS, load_rig

from ..db import RigRow
from ..problems import Problem
from ..security import Principal
from ..settings import Settings


def rig_doc_for(session: Session, who: Principal, ref: str) -> dict:
    """A built-in rig name, or the id or name of one of the tenant's rigs → rig document."""
    if ref in BUILTIN_RIGS:
        return load_rig(ref).to_json_dict()
    row = session.scalar(select(RigRow).where(RigRow.tenant_id == who.tenant_id, or_(RigRow.id == ref, RigRow.name == ref)))
    if row is None:
        raise Problem(422, "Unknown rig", f"rig {ref!r} is neither built-in ({', '.join(BUILTIN_RIGS)}) nor one of your rigs",
                      errors=[{"loc": "rig", "msg": "unknown rig"}])
    return row.doc


def check_ride_limits(ride: RideFile, settings: Settings) -> None:
    """Service limits on a ride (422): keyframe count, output rate, planned duration."""
    errs = []
    if len(ride.keyframes) > settings.max_keyframes:
        errs.append({"loc": "keyframes", "msg": f"{len(ride.keyframes)} items exceed the service limit of {settings.max_keyframes}"})
    if ride.output_rate_hz > settings.max_output_rate_hz:
        errs.append({"loc": "output_rate_hz", "msg": f"{ride.output_rate_hz} Hz exceeds the service limit of {settings.max_output_rate_hz} Hz"})
    authored = 0.0
    extra = 0.0
    for it in ride.keyframes:
        if isinstance(it, Keyframe):
            extra += it.hold
            if it.t is not None:
                authored = max(authored, it.t)
        elif isinstance(it, SineMotion):
            extra += it.duration
    if authored + extra > settings.max_ride_duration_s:
        errs.append({"loc": "keyframes", "msg": f"the ride lasts at least {authored + extra:.1f} s, over the service limit of {settings.max_ride_duration_s} s"})
    if errs:
        raise Problem(422, "Ride exceeds service limits", errs[0]["msg"], errors=errs)


def validate_ride(doc: dict) -> RideFile:
    try:
        return RideFile.model_validate(doc)
    except ValidationError as exc:
        e = format_pydantic_errors(exc)
        raise Problem(422, "Invalid ride", str(e), errors=e.errors) from None
