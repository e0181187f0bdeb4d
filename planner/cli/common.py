"""What the commands share: JSON and table output, the rig argument, the progress bar."""

from __future__ import annotations

import json
import sys
from contextlib import contextmanager
from typing import Any, Sequence


def _print_json(obj: Any) -> None:
    sys.stdout.write(json.dumps(obj, indent=2, default=str) + "\n")


def _console():
    from rich.console import Console

    return Console()


def _table(title: str, columns: Sequence[str], rows: Sequence[Sequence[Any]]) -> None:
    from rich.markup import escape
    from rich.table import Table

    t = Table(title=escape(title))
    for c in columns:
        t.add_column(escape(c), justify="right" if c not in ("name", "check", "cable") else "left")
    for r in rows:
        t.add_row(*[escape(f"{v:.4f}" if isinstance(v, float) else str(v)) for v in r])
    _console().print(t)


def _rig(args):
    from ..rigs.loading import load_rig

    return load_rig(args.rig)


def _pose_arg(p):
    p.add_argument("--pose", nargs=6, type=float, required=True, metavar=("X", "Y", "Z", "ALPHA", "BETA", "GAMMA"),
                   help="x y z [m], alpha beta gamma [deg], Z-Y-X Euler angles")


def _common(p):
    p.add_argument("--rig", default="williams2007", help="built-in rig name or rig file (default: williams2007)")
    p.add_argument("--json", action="store_true", help="JSON on stdout")


@contextmanager
def _progress(enabled: bool, overall=None):
    """A rich progress bar on a terminal; a no-op callback otherwise. `overall(stage,
    fraction)` maps a stage's progress to the whole (default: the compile's stages)."""
    if not enabled or not sys.stderr.isatty():
        yield lambda stage, fraction: None
        return
    from rich.console import Console
    from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn

    if overall is None:
        from ..pipeline import overall_progress as overall
    with Progress(TextColumn("{task.description:<14}"), BarColumn(), TextColumn("{task.percentage:>3.0f}%"), TimeElapsedColumn(),
                  console=Console(stderr=True), transient=True) as bar:
        task = bar.add_task("starting", total=1.0)

        def cb(stage: str, fraction: float) -> None:
            bar.update(task, description=stage, completed=overall(stage, fraction))

        yield cb
