"""`vss`: the command-line shell over the planner. It parses, calls, prints, maps errors.

Exit codes: 0 ok, 2 bad input, 3 infeasible or failed verification, 1 anything unexpected.
Heavy modules are imported inside the commands so that `vss --help` stays fast.
"""

from __future__ import annotations

import argparse
import sys
from typing import Sequence

from .. import __version__
from .common import _print_json


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="vss", description="Ride planner for the nine-cable Vehicle Simulation System.")
    ap.add_argument("--version", action="version", version=f"vss {__version__}")
    sub = ap.add_subparsers(dest="command", required=True, metavar="COMMAND")

    _register_commands(sub)
    return ap


def _register_commands(sub) -> None:
    """The snapshot commands (ik, fk, tensions, feasibility, workspace, rigs, schema), the ride
    commands (compile, verify, plot), then commands that other installed packages
    offer in the entry-point group `vss.commands` (the service's serve, worker and keys, when it
    is installed): the planner never imports them itself."""
    from importlib.metadata import entry_points

    from .rides import register as ride_commands
    from .snapshots import register as snapshot_commands

    snapshot_commands(sub)
    ride_commands(sub)
    for ep in sorted(entry_points(group="vss.commands"), key=lambda e: e.name):
        ep.load()(sub)


def main(argv: Sequence[str] | None = None) -> int:
    from ..base.errors import VssError

    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.func(args) or 0)
    except VssError as exc:
        if getattr(args, "json", False):
            _print_json(exc.to_dict())
        sys.stderr.write(f"vss: error: {exc}\n")
        return exc.exit_code
    except KeyboardInterrupt:
        sys.stderr.write("vss: interrupted\n")
        return 130
