"""Rig loading and validation: built-in rigs, rig files and documents to a validated `Rig`
(the checks that need kinematics, statics and interference live here, above the physics)."""

from __future__ import annotations

from functools import cache
from importlib import resources
from pathlib import Path

import numpy as np
from pydantic import ValidationError

from ..base.documents import parse_document, read_text
from ..base.errors import InputError, format_pydantic_errors
from ..base.units import RANK_TOL
from ..model.rig import Rig, RigFile, rig_from_file


def validated_rig(rf: RigFile, *, home_interference: bool = True) -> Rig:
    """The numeric model of a rig file, checked at its home pose: lengths in range, a full-rank
    structure matrix, wrench-feasible at rest and (`home_interference`) no cables that cross
    or cut the cockpit there."""
    rig = rig_from_file(rf)
    _check_home(rig, interference=home_interference)
    return rig


def _check_home(rig: Rig, *, interference: bool = True) -> None:
    from ..physics.kinematics import lengths_from_transforms, structure_matrices_from_transforms
    from ..physics.transforms import transforms_from_poses

    T = transforms_from_poses(rig.home_pose)
    L = lengths_from_transforms(rig, T)
    lim = rig.limits
    for i, li in enumerate(L):
        if not lim.length_min_m <= li <= lim.length_max_m:
            raise InputError(
                f"cable {i + 1} is {li:.4f} m long at the home pose, outside [{lim.length_min_m}, {lim.length_max_m}] m",
                location="home_pose",
            )
    S = structure_matrices_from_transforms(rig, T)
    if np.linalg.matrix_rank(S, tol=RANK_TOL) < 6:
        raise InputError("the structure matrix is rank-deficient at the home pose (degenerate geometry)", location="cables")
    from ..physics.feasibility import static_tension_margins

    margin = float(static_tension_margins(rig, T, lim.tension_min_N, lim.tension_max_N))
    if margin < 0:
        raise InputError(
            f"the home pose is not wrench-feasible: holding it still needs tensions outside "
            f"[{lim.tension_min_N}, {lim.tension_max_N}] N (tension margin {margin:.1f} N)",
            location="home_pose",
        )
    if not interference:
        return
    # interference at home: cables that cross or cut the cockpit there can never be verified
    from ..verification.interference import interference_distances

    sf = rig.file.safety
    gap = interference_distances(sf, rig.anchors, rig.attachments, T[None, :3, :3], T[None, :3, 3], body_threshold=sf.clearance_m)
    if gap["pairs"] and gap["cable_cable"].min() < sf.clearance_m:
        i, j = gap["pairs"][int(np.argmin(gap["cable_cable"][0]))]
        raise InputError(f"cables {i + 1} and {j + 1} are {gap['cable_cable'].min():.4f} m apart at the home pose "
                         f"(clearance {sf.clearance_m} m): they cross or touch", location="cables")
    if gap["cable_body"].min() < sf.clearance_m:
        c = int(np.argmin(gap["cable_body"][0]))
        raise InputError(f"cable {c + 1} passes {gap['cable_body'].min():.4f} m from the cockpit box at the home pose "
                         f"(clearance {sf.clearance_m} m)", location="safety.body_box")


BUILTIN_RIGS = ("williams2007",)


@cache
def _builtin(name: str) -> Rig:
    text = resources.files("planner.rigs").joinpath(f"{name}.yaml").read_text()
    return rig_from_document(text, source=f"built-in rig {name}")


def load_rig(spec: str | Path | dict | RigFile | Rig) -> Rig:
    """A rig from a built-in name, a YAML/JSON file path, a parsed document or a model."""
    if isinstance(spec, Rig):
        return spec
    if isinstance(spec, RigFile):
        return validated_rig(spec)
    if isinstance(spec, dict):
        return rig_from_document(spec)
    s = str(spec)
    if s in BUILTIN_RIGS:
        return _builtin(s)
    path = Path(s)
    if not path.is_file() and not path.is_dir():
        raise InputError(f"no built-in rig or rig file named {s!r} (built-ins: {', '.join(BUILTIN_RIGS)})", location="rig")
    return rig_from_document(read_text(path, what="rig file"), source=str(path))


def rig_from_document(doc: str | dict, *, source: str = "rig", home_interference: bool = True) -> Rig:
    """A rig from a document (YAML/JSON text or a mapping). `home_interference=False` for the
    rig a track carries: it may hold a ride's tightened clearance, and the track is judged by
    its own samples."""
    text = doc if isinstance(doc, str) else None
    data = parse_document(doc, source=source) if text is not None else doc
    if not isinstance(data, dict):
        raise InputError(f"{source} must be a mapping with the keys of a rig file")
    try:
        rf = RigFile.model_validate(data)
    except ValidationError as exc:
        raise format_pydantic_errors(exc, model=RigFile, text=text, source=source if text is not None else None) from None
    return validated_rig(rf, home_interference=home_interference)
