"""What the commands share: JSON and table output, the rig argument, output paths checked before
any work, the start time, the progress bar, help texts, and errors as lines on stderr."""

from __future__ import annotations

import argparse
import json
import os
import sys
from contextlib import contextmanager
from pathlib import Path
from typing import Any, Sequence

EXIT_CODES = "exit codes: 0 ok, 2 bad input (files, options, values), 3 infeasible or failed verification"
#: Width of rich output when stdout is not a terminal: lines are never wrapped for pipes and files.
PIPE_WIDTH = 10_000


class HelpFormatter(argparse.RawDescriptionHelpFormatter):
    """Help as written (examples keep their lines), defaults shown where an option has one."""

    def _get_help_string(self, action):
        text = action.help or ""
        if "%(default)" not in text and action.default not in (None, False, argparse.SUPPRESS) and action.option_strings \
                and "default" not in text:
            text += " (default: %(default)s)"
        return text


#: The memory tier of `vss compile --cache`: one process gains nothing from keeping its own
#: samples, only the small steps it meets twice (the look-ahead's keyframe checks); what a
#: later process reuses is on disk.
CLI_MEMORY_BYTES = 16 * 2**20


def add_command(sub, name: str, summary: str, examples: Sequence[str] = (), more: str = "") -> argparse.ArgumentParser:
    """A subcommand whose --help shows `summary`, `more`, its examples and the exit codes."""
    epilog = ""
    if examples:
        epilog = "examples:\n" + "\n".join(f"  {e}" for e in examples) + "\n\n"
    return sub.add_parser(name, help=summary, description=summary + (f"\n\n{more}" if more else ""),
                          epilog=epilog + EXIT_CODES, formatter_class=HelpFormatter)


def _print_json(obj: Any) -> None:
    sys.stdout.write(json.dumps(obj, indent=2, default=str) + "\n")


def _console(stderr: bool = False):
    """A rich console; for a pipe or a file as wide as a line needs (no hard wrap at 80)."""
    from rich.console import Console

    stream = sys.stderr if stderr else sys.stdout
    if stream.isatty():
        return Console(stderr=stderr)
    return Console(stderr=stderr, width=PIPE_WIDTH, soft_wrap=True)


def _table(title: str, columns: Sequence[str], rows: Sequence[Sequence[Any]]) -> None:
    from rich.markup import escape
    from rich.table import Table

    t = Table(title=escape(title))
    for c in columns:
        t.add_column(escape(c), justify="right" if c not in ("name", "check", "cable", "in range") else "left")
    for r in rows:
        t.add_row(*[escape(f"{v:.4f}" if isinstance(v, float) else str(v)) for v in r])
    _console().print(t)


def _rig(args):
    from ..rigs.loading import load_rig

    return load_rig(args.rig)


def _pose_arg(p):
    p.add_argument("--pose", nargs=6, type=float, required=True, metavar=("X", "Y", "Z", "ALPHA", "BETA", "GAMMA"),
                   help="x y z [m], alpha beta gamma [deg], Z-Y-X Euler angles")


def _common(p, *, rig: bool = True):
    if rig:
        p.add_argument("--rig", default="williams2007", metavar="NAME|FILE", help="built-in rig name or rig file")
    p.add_argument("--json", action="store_true", help="machine-readable JSON on stdout instead of tables")


def output_file(path: str, option: str, example: str) -> Path:
    """`path` as a file to write, checked before any work: not a directory, and under a
    directory that exists or can be made (missing parents are created on writing)."""
    p = Path(path)
    if p.is_dir():
        raise _bad(option, path, f"is a directory; give a file name, e.g. {p / example}")
    _writable_parent(p, option, path)
    return p


def output_dir(path: str, option: str) -> Path:
    """`path` as a directory to write files into (made if missing), checked before any work."""
    p = Path(path)
    if p.exists() and not p.is_dir():
        raise _bad(option, path, "exists and is not a directory; give a directory for the files")
    if not p.exists():
        _writable_parent(p, option, path)
    elif not os.access(p, os.W_OK):
        raise _bad(option, path, "is not writable")
    return p


def _writable_parent(p: Path, option: str, path: str) -> None:
    for parent in p.absolute().parents:
        if parent.exists():
            if not parent.is_dir():
                raise _bad(option, path, f"{parent} is a file, not a directory")
            if not os.access(parent, os.W_OK | os.X_OK):
                raise _bad(option, path, f"cannot create files in {parent} (permission denied)")
            return


def _bad(option: str, path: str, why: str):
    from ..base.errors import InputError

    return InputError(f"{option} {path}: {why}")


def start_time_ns(text: str | None) -> int:
    """`--start-time`: seconds since the Unix epoch (`1700000000`, `1700000000.5`, to the
    nanosecond) or an ISO 8601 time with a zone (`2026-01-01T12:00:00Z`) → ns."""
    from datetime import datetime, timedelta, timezone
    from decimal import Decimal, InvalidOperation

    from ..base.errors import InputError

    if text is None:
        return 0
    try:
        ns = Decimal(text) * 1_000_000_000
    except InvalidOperation:
        ns = None
    if ns is not None:
        if not ns.is_finite():
            raise InputError(f"--start-time {text}: not a time")
        if ns != ns.to_integral_value():
            raise InputError(f"--start-time {text}: at most nine decimals (nanoseconds)")
        return _start_in_range(int(ns), text)
    try:
        dt = datetime.fromisoformat(text)
    except ValueError:
        raise InputError(f"--start-time {text}: give seconds since 1970-01-01 UTC or an ISO 8601 time with a zone, "
                         "e.g. 2026-01-01T12:00:00Z") from None
    if dt.tzinfo is None:
        raise InputError(f"--start-time {text}: add the time zone (Z or ±HH:MM): a time without one is not one instant")
    return _start_in_range((dt - datetime(1970, 1, 1, tzinfo=timezone.utc)) // timedelta(microseconds=1) * 1000, text)


def _start_in_range(ns: int, text: str) -> int:
    from ..base.errors import InputError
    from ..export.track_file import STAMP_MAX_NS

    if not 0 <= ns < STAMP_MAX_NS:
        raise InputError(f"--start-time {text}: the start time must be from 1970-01-01 UTC to 2038-01-19 (header stamps "
                         "carry int32 seconds)")
    return ns


def print_error(exc: BaseException) -> None:
    """A planner error on stderr: every error of an input error on its own line
    (`file:line:column: field: message`)."""
    from ..base.errors import InputError, error_line

    errors = getattr(exc, "errors", None) if isinstance(exc, InputError) else None
    if errors and len(errors) > 1:
        lines = [f"vss: error: {len(errors)} errors:"] + [f"  {error_line(e)}" for e in errors]
        sys.stderr.write("\n".join(lines) + "\n")
    else:
        sys.stderr.write(f"vss: error: {exc}\n")


def os_error_text(exc: OSError) -> str:
    names = [str(n) for n in (exc.filename, exc.filename2) if n is not None]
    return f"{' → '.join(names)}: {exc.strerror or exc}" if names else str(exc.strerror or exc)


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
