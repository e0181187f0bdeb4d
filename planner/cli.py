"""`vss`: the command-line shell over the planner. It parses, calls, prints, maps errors.

Exit codes: 0 ok, 2 bad input, 3 infeasible or failed verification, 1 anything unexpected.
Heavy modules are imported inside the commands so that `vss --help` stays fast.
"""

from __future__ import annotations

import argparse
import json
import sys
from typing import Any, Sequence

from . import __version__


def _print_json(obj: Any) -> None:
    sys.stdout.write(json.dumps(obj, indent=2) + "\n")


def _console():
    from rich.console import Console

    return Console()


def _table(title: str, columns: Sequence[str], rows: Sequence[Sequence[Any]]) -> None:
    from rich.table import Table

    t = Table(title=title)
    for c in columns:
        t.add_column(c, justify="right" if c not in ("name", "check", "cable") else "left")
    for r in rows:
        t.add_row(*[f"{v:.4f}" if isinstance(v, float) else str(v) for v in r])
    _console().print(t)


def _rig(args):
    from .rig import load_rig

    return load_rig(args.rig)


# ------------------------------------------------------------------------------- snapshots


def cmd_ik(args) -> int:
    from .analysis import ik

    rig = _rig(args)
    out = ik(rig, args.pose)
    if args.json:
        _print_json(out)
    else:
        _table(f"IK on {rig.name}", ["cable", "length [m]"], [(rig.cable_names[i], v) for i, v in enumerate(out["lengths_m"])])
        _table("platform points in {B}", ["name", "x [m]", "y [m]", "z [m]"], [(k, *v) for k, v in out["platform_points_m"].items()])
    return 0


def cmd_fk(args) -> int:
    from .analysis import fk

    rig = _rig(args)
    out = fk(rig, args.lengths)
    if args.json:
        _print_json(out)
    else:
        _table(f"FK on {rig.name} (residual {out['residual_m']:.2e} m)", list(out["pose"].keys()), [list(out["pose"].values())])
    return 0


def cmd_tensions(args) -> int:
    from .analysis import tensions

    rig = _rig(args)
    out = tensions(rig, args.pose, args.method, args.lower, args.reference)
    if args.json:
        _print_json(out)
    else:
        _table(
            f"{args.method} tensions on {rig.name}: {'feasible' if out['feasible'] else 'NOT feasible'}",
            ["cable", "tension [N]"],
            [(rig.cable_names[i], v) for i, v in enumerate(out["tensions_N"])],
        )
    return 0


def cmd_feasibility(args) -> int:
    from .analysis import feasibility

    rig = _rig(args)
    out = feasibility(rig, args.pose, args.margin)
    if args.json:
        _print_json(out)
    else:
        verdict = "feasible" if out["feasible"] else "NOT feasible"
        _console().print(f"{verdict}: tension margin {out['tension_margin_N']:.2f} N (required {args.margin} N)")
    return 0


def cmd_rigs(args) -> int:
    from .rig import BUILTIN_RIGS, load_rig

    rows = []
    for name in BUILTIN_RIGS:
        r = load_rig(name)
        rows.append({"name": name, "cables": r.n_cables, "mass_kg": r.mass, "limits": r.limits.to_dict()})
    if args.json:
        _print_json(rows)
    else:
        _table("built-in rigs", ["name", "cables", "mass [kg]"], [(r["name"], r["cables"], r["mass_kg"]) for r in rows])
    return 0


def cmd_schema(args) -> int:
    if args.kind == "rig":
        from .rig import rig_json_schema

        _print_json(rig_json_schema())
    else:
        from .ride import ride_json_schema

        _print_json(ride_json_schema())
    return 0


# ----------------------------------------------------------------------------------- parser


def _pose_arg(p):
    p.add_argument("--pose", nargs=6, type=float, required=True, metavar=("X", "Y", "Z", "ALPHA", "BETA", "GAMMA"),
                   help="x y z [m], alpha beta gamma [deg], Z-Y-X Euler angles")


def _common(p):
    p.add_argument("--rig", default="williams2007", help="built-in rig name or rig file (default: williams2007)")
    p.add_argument("--json", action="store_true", help="JSON on stdout")


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="vss", description="Ride planner for the nine-cable Vehicle Simulation System.")
    ap.add_argument("--version", action="version", version=f"vss {__version__}")
    sub = ap.add_subparsers(dest="command", required=True, metavar="COMMAND")

    p = sub.add_parser("ik", help="inverse kinematics: pose → cable lengths")
    _pose_arg(p)
    _common(p)
    p.set_defaults(func=cmd_ik)

    p = sub.add_parser("fk", help="forward kinematics: cable lengths → pose")
    p.add_argument("--lengths", nargs="+", type=float, required=True, metavar="L", help="cable lengths [m], cable order")
    _common(p)
    p.set_defaults(func=cmd_fk)

    p = sub.add_parser("tensions", help="static tension distribution at a pose (zero external wrench)")
    _pose_arg(p)
    p.add_argument("--method", choices=["particular", "nnls", "lower", "qp"], default="qp")
    p.add_argument("--lower", nargs="+", type=float, metavar="T", help="lower cable tensions for --method lower [N] (default t_min)")
    p.add_argument("--reference", type=float, default=None, help="reference tension of --method qp [N] (default mid-range)")
    _common(p)
    p.set_defaults(func=cmd_tensions)

    p = sub.add_parser("feasibility", help="exact static wrench feasibility and tension margin of a pose")
    _pose_arg(p)
    p.add_argument("--margin", type=float, default=0.0, help="required tension margin [N]")
    _common(p)
    p.set_defaults(func=cmd_feasibility)

    p = sub.add_parser("rigs", help="list the built-in rigs")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=cmd_rigs)

    p = sub.add_parser("schema", help="JSON Schema of a file format")
    p.add_argument("kind", choices=["rig", "ride"])
    p.set_defaults(func=cmd_schema)

    _register_more(sub)
    return ap


def _register_more(sub) -> None:
    """Commands of later modules (compile, verify, plot, serve) register here."""
    from .cli_ride import register as ride_commands
    from .cli_service import register as service_commands

    ride_commands(sub)
    service_commands(sub)


def main(argv: Sequence[str] | None = None) -> int:
    from .errors import VssError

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


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
