"""`vss`: the command-line shell over the planner. It parses, calls, prints, maps errors.

Exit codes: 0 ok, 2 bad input, 3 infeasible or failed verification; no traceback for any of
them (errors are one line each on stderr). 1 is left for bugs, which do show their traceback.
Heavy modules are imported inside the commands so that `vss --help` stays fast.
"""

from __future__ import annotations

import argparse
import sys
from typing import Sequence

from .. import __version__
from .common import EXIT_CODES, HelpFormatter, _print_json, os_error_text, print_error

EXAMPLES = """examples:
  vss compile rides/car_chicane.yaml -o out/car_chicane.mcap   # ride → verified track
  vss verify out/car_chicane.mcap                              # re-verify a track file
  vss plot out/car_chicane.mcap -o out/plots                   # PNG plots of a ride or track
  vss ik --pose 0.2 0.6 1.5 15 10 5                            # pose → cable lengths
  vss workspace --orientation 0 0 0 --grid 50                  # workspace volume and plot
  vss cue rides/telemetry/car_lap.csv -o out/car_lap_cue.yaml  # vehicle telemetry → a cued ride
  vss COMMAND --help                                           # a command's options and examples
  eval "$(vss completion bash)"                                # shell completion (bash or zsh)

"""


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="vss", description="Ride planner for the nine-cable Vehicle Simulation System.",
                                 epilog=EXAMPLES + EXIT_CODES, formatter_class=HelpFormatter)
    ap.add_argument("--version", action="version", version=f"vss {__version__}", help="print the planner version and exit")
    sub = ap.add_subparsers(dest="command", required=True, metavar="COMMAND")

    _register_commands(sub)
    return ap


def _register_commands(sub) -> None:
    """The snapshot commands (ik, fk, tensions, feasibility, workspace, rigs, schema), the ride
    commands (compile, verify, plot), shell completion, then commands that other installed
    packages offer in the entry-point group `vss.commands` (the service's serve, worker and
    keys, when it is installed): the planner never imports them itself."""
    from importlib.metadata import entry_points

    from .completion import register as completion_command
    from .cue import register as cue_command
    from .rides import register as ride_commands
    from .snapshots import register as snapshot_commands

    snapshot_commands(sub)
    ride_commands(sub)
    cue_command(sub)
    completion_command(sub)
    for ep in sorted(entry_points(group="vss.commands"), key=lambda e: e.name):
        ep.load()(sub)


def main(argv: Sequence[str] | None = None) -> int:
    from ..base.errors import VssError
    from ..base.memory import keep_freed_memory

    keep_freed_memory()  # (a program of the project's: freed arrays' memory kept for the next ones)
    parser = build_parser()
    args = parser.parse_args(argv)
    args.vss_parser = parser
    try:
        return int(args.func(args) or 0)
    except VssError as exc:
        if getattr(args, "json", False):
            _print_json(exc.to_dict())
        print_error(exc)
        return exc.exit_code
    except BrokenPipeError:  # `vss ... | head`: the reader is gone, nothing more to say
        import os

        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0
    except OSError as exc:  # a file the user named cannot be written or read
        if getattr(args, "json", False):
            _print_json({"error": type(exc).__name__, "message": os_error_text(exc)})
        sys.stderr.write(f"vss: error: {os_error_text(exc)}\n")
        return 2
    except KeyboardInterrupt:
        sys.stderr.write("vss: interrupted\n")
        return 130
