"""A cued ride as text: YAML with one flow-style line per pose (or JSON), deterministic."""

from __future__ import annotations

import json


def _num(v: float) -> str:
    r = repr(float(v))
    return "0" if r in ("0.0", "-0.0") else r.removesuffix(".0")


def ride_text(doc: dict, *, json_: bool = False) -> str:
    """The ride document `doc` (a ride with sampled motions) as YAML or JSON text."""
    if json_:
        return json.dumps(doc, separators=(",", ":")) + "\n"
    import yaml

    head = {k: v for k, v in doc.items() if k != "keyframes"}
    lines = [yaml.safe_dump(head, sort_keys=False, allow_unicode=True, width=120).rstrip("\n"), "keyframes:"]
    for item in doc["keyframes"]:
        rest = {k: v for k, v in item.items() if k != "poses"}
        first = True
        for k, v in rest.items():
            val = f"[{', '.join(_num(x) for x in v)}]" if isinstance(v, list) else json.dumps(v)
            lines.append(f"{'  - ' if first else '    '}{k}: {val}")
            first = False
        if "poses" in item:
            lines.append("    poses:")
            lines.extend(f"      - [{', '.join(_num(x) for x in p)}]" for p in item["poses"])
    return "\n".join(lines) + "\n"
