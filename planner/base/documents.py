"""Documents at the boundary: YAML/JSON text to Python objects, and canonical JSON."""

from __future__ import annotations

from typing import Any

from .errors import InputError


def parse_document(text: str, *, source: str = "document") -> Any:
    """YAML or JSON text → Python object (JSON is YAML); a clear error on syntax errors."""
    import yaml

    try:
        return yaml.safe_load(text)
    except yaml.YAMLError as exc:
        raise InputError(f"{source} is not valid YAML/JSON: {exc}") from None
