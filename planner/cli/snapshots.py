"""`vss ik | fk | tensions | feasibility | workspace | rigs | schema`: snapshot commands."""

from __future__ import annotations

from .common import _common, _console, _pose_arg, _print_json, _rig, _table


def cmd_ik(args) -> int:
    from ..tools.analysis import ik

    rig = _rig(args)
    out = ik(rig, args.pose)
    if args.json:
        _print_json(out)
    else:
        _table(f"IK on {rig.name}", ["cable", "length [m]"], [(rig.cable_names[i], v) for i, v in enumerate(out["lengths_m"])])
        _table("platform points in {B}", ["name", "x [m]", "y [m]", "z [m]"], [(k, *v) for k, v in out["platform_points_m"].items()])
    return 0


def cmd_fk(args) -> int:
    from ..tools.analysis import fk

    rig = _rig(args)
    out = fk(rig, args.lengths)
    if args.json:
        _print_json(out)
    else:
        _table(f"FK on {rig.name} (residual {out['residual_m']:.2e} m)", list(out["pose"].keys()), [list(out["pose"].values())])
    return 0


def cmd_tensions(args) -> int:
    from ..tools.analysis import tensions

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
    from ..tools.analysis import feasibility

    rig = _rig(args)
    out = feasibility(rig, args.pose, args.margin)
    if args.json:
        _print_json(out)
    else:
        verdict = "feasible" if out["feasible"] else "NOT feasible"
        _console().print(f"{verdict}: tension margin {out['tension_margin_N']:.2f} N (required {args.margin} N)")
    return 0


def cmd_workspace(args) -> int:
    from ..tools.workspace import plot_workspace, workspace_map
    from .common import _progress

    rig = _rig(args)
    with _progress(not args.json, overall=lambda stage, fraction: fraction) as cb:
        ws = workspace_map(rig, orientation_deg=args.orientation, accel_m_s2=args.accel, angular_accel_rad_s2=args.angular_accel,
                           margin_N=args.margin, grid=args.grid, bounds=args.bounds, progress=cb)
    out = ws.summary()
    if args.plot != "-":
        out["plot"] = str(plot_workspace(ws, args.plot))
    if args.npz:
        out["npz"] = str(ws.save_npz(args.npz))
    if args.json:
        _print_json(out)
        return 0
    a, b, g = out["orientation_deg"]
    fails = out["failing_points"]
    _table(
        f"workspace of {rig.name} at α β γ = {a:g}° {b:g}° {g:g}°",
        ["check", "value"],
        [
            ("volume [m³]", out["volume_m3"]),
            ("wrench-feasible volume [m³]", out["wrench_feasible_volume_m3"]),
            ("feasible points", f"{out['feasible_points']} of {out['points']} ({100 * out['feasible_fraction']:.1f} %)"),
            ("grid", "×".join(map(str, out["grid"])) + f", cell {out['cell_m3'] * 1e6:.0f} cm³"),
            ("acceleration box", f"|a| ≤ {args.accel:g} m/s², |α| ≤ {args.angular_accel:g} rad/s²"),
            ("tension margin", f"≥ {args.margin:g} N (best {out['best_tension_margin_N']:.1f} N)"),
            ("feasible extent [m]", "" if out["feasible_extent_m"] is None else
             "  ".join(f"{n} {lo:.2f}…{hi:.2f}" for n, (lo, hi) in zip("xyz", out["feasible_extent_m"]))),
            ("out: tension / length", f"{fails['tension']} / {fails['length']}"),
            ("out: cable–cable / cable–body", f"{fails['cable_cable']} / {fails['cable_body']}"),
            ("out: floor / ceiling", f"{fails['floor']} / {fails['ceiling']}"),
            ("computed in [s]", out["seconds"]),
        ],
    )
    for k in ("plot", "npz"):
        if k in out:
            _console().print(f"wrote {out[k]}")
    return 0


def cmd_rigs(args) -> int:
    from ..rigs.loading import BUILTIN_RIGS, load_rig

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
        from ..model.rig import rig_json_schema

        _print_json(rig_json_schema())
    else:
        from ..model.ride import ride_json_schema

        _print_json(ride_json_schema())
    return 0


def register(sub) -> None:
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

    p = sub.add_parser("workspace", help="wrench-feasible, interference-free workspace at one orientation on a grid: volume and plot")
    p.add_argument("--orientation", nargs=3, type=float, default=[0.0, 0.0, 0.0], metavar=("ALPHA", "BETA", "GAMMA"),
                   help="Z-Y-X Euler angles [deg] (default 0 0 0)")
    p.add_argument("--accel", type=float, default=0.0, metavar="A",
                   help="every point must support every linear acceleration with |a_x|, |a_y|, |a_z| ≤ A [m/s²] (default 0: static)")
    p.add_argument("--angular-accel", type=float, default=0.0, metavar="B", help="… and angular acceleration |α_i| ≤ B [rad/s²] (default 0)")
    p.add_argument("--margin", type=float, default=0.0, help="required tension margin [N] (default 0)")
    p.add_argument("--grid", type=int, default=50, help="points per axis (default 50)")
    p.add_argument("--bounds", nargs=6, type=float, default=None, metavar=("XMIN", "XMAX", "YMIN", "YMAX", "ZMIN", "ZMAX"),
                   help="grid box [m] (default: the anchors' bounding box, floor to ceiling)")
    p.add_argument("--plot", default="workspace.png", metavar="PNG", help="plot file (default workspace.png; '-' for none)")
    p.add_argument("--npz", default=None, metavar="FILE", help="also save the grid arrays as numpy .npz")
    _common(p)
    p.set_defaults(func=cmd_workspace)

    p = sub.add_parser("rigs", help="list the built-in rigs")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=cmd_rigs)

    p = sub.add_parser("schema", help="JSON Schema of a file format")
    p.add_argument("kind", choices=["rig", "ride"])
    p.set_defaults(func=cmd_schema)
