"""Exceptions of the planner. Every error names what it is about.

The CLI maps `InputError` to exit code 2 and `InfeasibleError`/`VerificationError` to exit 3;
the service maps them to RFC 9457 problems. No other exception type is expected to escape the
library for bad input.
"""

from __future__ import annotations

import re
from typing import Any


class VssError(Exception):
    """Base class of every error the planner raises on purpose."""

    exit_code = 1

    def to_dict(self) -> dict[str, Any]:
        return {"error": type(self).__name__, "message": str(self)}


class InputError(VssError, ValueError):
    """A rig, ride or argument is malformed. `location` is the path of the offending field."""

    exit_code = 2

    def __init__(self, message: str, *, location: str | None = None, errors: list[dict] | None = None):
        self.location = location
        self.errors = errors or [{"loc": location, "msg": message}]
        super().__init__(f"{location}: {message}" if location else message)

    def to_dict(self) -> dict[str, Any]:
        return {"error": "InputError", "message": str(self), "errors": self.errors}


class UnreachableError(VssError, ValueError):
    """Forward kinematics found no pose for the given cable lengths."""

    exit_code = 2

    def __init__(self, message: str, *, residual_m: float):
        self.residual_m = float(residual_m)
        super().__init__(f"{message} (residual {self.residual_m:.3g} m)")

    def to_dict(self) -> dict[str, Any]:
        return {"error": "UnreachableError", "message": str(self), "residual_m": self.residual_m}


class InfeasibleError(VssError):
    """The ride cannot be executed within the limits. `report` is a JSON-able dict of violations."""

    exit_code = 3

    def __init__(self, message: str, *, report: dict[str, Any]):
        self.report = report
        super().__init__(message)

    def to_dict(self) -> dict[str, Any]:
        return {"error": "InfeasibleError", "message": str(self), "report": self.report}


class VerificationError(VssError):
    """A sampled track failed independent verification; it must never be exported."""

    exit_code = 3

    def __init__(self, message: str, *, report: dict[str, Any]):
        self.report = report
        super().__init__(message)

    def to_dict(self) -> dict[str, Any]:
        return {"error": "VerificationError", "message": str(self), "report": self.report}


#: Union tags pydantic puts into error locations; users never wrote them.
_UNION_TAGS = {"keyframe", "motion"}


def _loc(parts: tuple) -> str:
    out = ""
    prev_index = False
    for p in parts:
        if isinstance(p, int):
            out += f"[{p}]"
            prev_index = True
            continue
        if not (p in _UNION_TAGS and prev_index) and str(p).isidentifier():  # not a union member's type tag
            out += f".{p}" if out else str(p)
        prev_index = False
    return out


def format_pydantic_errors(exc: Any, prefix: str = "") -> InputError:
    """One `InputError` from a pydantic `ValidationError`, naming every offending field
    (``keyframes[3].pose``)."""
    items = []
    for err in exc.errors():
        loc = _loc(tuple(err.get("loc", ())))
        msg = str(err.get("msg", "invalid")).removeprefix("Value error, ")
        m = re.match(r"^([A-Za-z_][\w\[\]\.]*): (.*)$", msg, re.S)
        if m and "[" in m.group(1):  # a model validator naming its own field: keyframes[3].t: ...
            loc = f"{loc}.{m.group(1)}" if loc else m.group(1)
            msg = m.group(2)
        loc = f"{prefix}.{loc}" if prefix and loc else (prefix or loc)
        items.append({"loc": loc, "msg": msg})
    first = items[0] if items else {"loc": prefix, "msg": "invalid"}
    more = f" (and {len(items) - 1} more)" if len(items) > 1 else ""
    return InputError(f"{first['msg']}{more}", location=first["loc"] or None, errors=items)
