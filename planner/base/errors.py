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
_UNION_TAGS = {"keyframe", "motion", "sine", "samples"}


def _loc(parts: tuple, *, tag_is_key: bool = False) -> str:
    """`keyframes[3].pose` from pydantic's location, without the union members' tags (which
    follow an index, or another tag); with `tag_is_key` (an invalid tag) the last part is kept."""
    out = ""
    after = False  # after an index or a skipped tag
    for n, p in enumerate(parts):
        if isinstance(p, int):
            out += f"[{p}]"
            after = True
            continue
        tag = p in _UNION_TAGS and after and not (tag_is_key and n == len(parts) - 1)
        if not tag and str(p).isidentifier():
            out += f".{p}" if out else str(p)
        after = tag
    return out


def pydantic_error_item(err: dict, skip: int = 0) -> tuple[str, str, tuple]:
    """(location, message, raw location) of one error of a pydantic `ValidationError.errors()`,
    its first `skip` location parts left out (FastAPI's "body"): ``keyframes[3].pose``, the
    message without pydantic's "Value error, ", and a model validator's message that names its
    own field (``keyframes[3].t: ...``) at that field."""
    raw = tuple(err.get("loc", ()))[skip:]
    loc = _loc(raw, tag_is_key=err.get("type") == "union_tag_invalid")
    msg = str(err.get("msg", "invalid")).removeprefix("Value error, ")
    m = re.match(r"^([A-Za-z_][\w\[\]\.]*): (.*)$", msg, re.S)
    if m and "[" in m.group(1):  # a model validator naming its own field: keyframes[3].t: ...
        loc = f"{loc}.{m.group(1)}" if loc else m.group(1)
        msg = m.group(2)
        raw = raw + tuple(int(x) if x.isdigit() else x for x in re.findall(r"[A-Za-z_]\w*|\d+", m.group(1)))
    return loc, msg, raw


def format_pydantic_errors(exc: Any, prefix: str = "", *, model: Any = None, text: str | None = None,
                           source: str | None = None) -> InputError:
    """One `InputError` from a pydantic `ValidationError` listing every offending field
    (``keyframes[3].pose``), in its message and in `errors`. With `model` (the validated pydantic
    class) an unknown key gets a "did you mean" among the keys allowed there; with the document's
    `text` (and `source`, its file name) every error carries its `line` and `column` and the
    message starts with ``source:line:column``."""
    items = []
    for err in exc.errors():
        loc, msg, raw = pydantic_error_item(err)
        if err.get("type") == "extra_forbidden" and model is not None and raw:
            msg += _suggestion(model, raw)
        item: dict[str, Any] = {"loc": f"{prefix}.{loc}" if prefix and loc else (prefix or loc), "msg": msg}
        if text is not None:
            from .locations import locate

            where = locate(text, raw, skip=frozenset(_UNION_TAGS))
            if where is not None:
                item["line"], item["column"] = where
                if source:
                    item["file"] = source
        items.append(item)
    if not items:
        items = [{"loc": prefix, "msg": "invalid"}]
    items.sort(key=lambda e: (e.get("line", 0), e.get("column", 0)))  # in file order when known (stable otherwise)
    message = error_line(items[0])
    if len(items) > 1:
        message += f" (and {len(items) - 1} more: {'; '.join(error_line(e) for e in items[1:])})"
    err = InputError(message, errors=items)
    err.location = items[0]["loc"] or None  # the first offending field (the message already names it)
    return err


def error_line(e: dict) -> str:
    """One error of an `InputError`'s `errors` as a line: ``file:line:column: loc: msg``."""
    where = ":".join(str(e[k]) for k in ("file", "line", "column") if e.get(k) is not None)
    body = f"{e['loc']}: {e['msg']}" if e.get("loc") else e["msg"]
    return f"{where}: {body}" if where else body


def _suggestion(model: Any, loc: tuple) -> str:
    """' (did you mean 'hold'?)' for an unknown key at `loc`, else the keys allowed there."""
    import difflib

    fields = _fields_at(model, loc[:-1])
    if not fields:
        return ""
    close = difflib.get_close_matches(str(loc[-1]), fields, n=1, cutoff=0.6)
    return f" (did you mean {close[0]!r}?)" if close else f" (keys here: {', '.join(fields)})"


def _fields_at(model: Any, loc: tuple) -> list[str] | None:
    """The field names of the pydantic model found at `loc` inside `model`, or None."""
    tp = model
    for part in loc:
        tp = _descend(tp, part)
        if tp is None:
            return None
    tp = _model_in(tp)
    return list(tp.model_fields) if tp is not None else None


def _strip(tp: Any) -> tuple[Any, tuple]:
    from typing import Annotated, get_args, get_origin

    meta: tuple = ()
    while get_origin(tp) is Annotated:
        tp, *extra = get_args(tp)
        meta += tuple(extra)
    return tp, meta


def _members(tp: Any) -> list[tuple[Any, tuple]]:
    import types
    from typing import Union, get_args, get_origin

    tp, meta = _strip(tp)
    if get_origin(tp) in (Union, types.UnionType):  # (a union's tag applies to each of its members)
        return [(m, meta + mm) for a in get_args(tp) if a is not type(None) for m, mm in _members(a)]
    return [(tp, meta)]


def _model_in(tp: Any) -> Any:
    from pydantic import BaseModel

    models = [m for m, _ in _members(tp) if isinstance(m, type) and issubclass(m, BaseModel)]
    return models[0] if len(models) == 1 else None


def _descend(tp: Any, part: Any) -> Any:
    from typing import Literal, Union, get_args, get_origin

    from pydantic import BaseModel

    members = _members(tp)
    if isinstance(part, str):
        tagged = [m for m, meta in members if any(getattr(x, "tag", None) == part for x in meta)]
        if tagged:  # a union member's tag (pydantic puts it into the location)
            return tagged[0] if len(tagged) == 1 else Union[tuple(tagged)]
        for m, _ in members:  # a discriminated union's tag: the member whose Literal field has it
            if isinstance(m, type) and issubclass(m, BaseModel) and part not in m.model_fields and any(
                    get_origin(f.annotation) is Literal and part in get_args(f.annotation) for f in m.model_fields.values()):
                return m
        for m, _ in members:
            if isinstance(m, type) and issubclass(m, BaseModel) and part in m.model_fields:
                return m.model_fields[part].annotation
            if get_origin(m) is dict:
                return get_args(m)[1]
        return None
    for m, _ in members:
        args = get_args(m)
        if get_origin(m) in (list, tuple, set, frozenset) and args:
            return args[0] if len(args) == 1 or args[-1] is Ellipsis else (args[part] if part < len(args) else None)
    return None
