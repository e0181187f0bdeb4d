"""Documents at the boundary: reading them, YAML/JSON text to Python objects (where a field is in
the text: `planner.base.locations`)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from .errors import InputError


def read_text(path: str | Path, *, what: str = "file") -> str:
    """The text of a document file, or an `InputError` naming the file (missing, a directory,
    not UTF-8, unreadable)."""
    p = Path(path)
    if p.is_dir():
        raise InputError(f"{p} is a directory, not a {what}")
    if not p.is_file():
        raise InputError(f"no {what} {str(p)!r}")
    try:
        return p.read_text(encoding="utf-8")
    except UnicodeDecodeError as exc:
        raise InputError(f"{p}: not UTF-8 text (byte {exc.start})") from None
    except OSError as exc:
        raise InputError(f"{p}: cannot read: {exc.strerror or exc}") from None


def parse_document(text: str, *, source: str = "document") -> Any:
    """YAML or JSON text → Python object (JSON is YAML); a syntax error names the source, line
    and column (`ride.yaml:3:7: not valid YAML/JSON: ...`)."""
    import yaml

    try:
        return yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f"{source}:{mark.line + 1}:{mark.column + 1}" if mark is not None else source
        problem = getattr(exc, "problem", None) or str(exc)
        context = getattr(exc, "context", None)
        raise InputError(f"{where}: not valid YAML/JSON: {problem}" + (f" ({context})" if context else "")) from None
