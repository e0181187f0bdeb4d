"""`vss ik | fk | tensions | feasibility | workspace | rigs | schema`: snapshot commands."""

from __future__ import annotations

import sys

from .common import _common, _console, _pose_arg, _print_json, _rig, _table, add_command


def _length_range(rig, lengths) -> list[dict]:
    """The cables whose length is outside the rig's [length_min_m, length_max_m]."""
    lim = rig.limits
    out = []
    for name, L in zip(rig.cable_names, lengths):
        if L > lim.length_max_m:
            out.append({"cable": name, "length_m": L, "limit": "length_max_m", "limit_m": lim.length_max_m})
        elif L < lim.length_min_m:
            out.append({"cable": name, "length_m": L, "limit": "length_min_m", "limit_m": lim.length_min_m})
    return out


def cmd_ik(args) -> int:
    """Exit 3 when a length is outside the rig's range: the pose is geometrically fine but the
    machine cannot reach it (the lengths are still printed, marked)."""
    from ..tools.analysis import ik

    rig = _rig(args)
    out = ik(rig, args.pose)
    bad = _length_range(rig, out["lengths_m"])
    out |= {"in_range": not bad, "out_of_range": bad}
    if args.json:
        _print_json(out)
    else:
        marks = {b["cable"]: f"NO: {'>' if b['limit'] == 'length_max_m' else '<'} {b['limit_m']:g} m" for b in bad}
        _table(f"IK on {rig.name}", ["cable", "length [m]", "in range"],
               [(rig.cable_names[i], v, marks.get(rig.cable_names[i], "yes")) for i, v in enumerate(out["lengths_m"])])
        _table("platform points in {B}", ["name", "x [m]", "y [m]", "z [m]"], [(k, *v) for k, v in out["platform_points_m"].items()])
    if bad:
        lim = rig.limits
        which = ", ".join(f"{b['cable']} {b['length_m']:.4f} m" for b in bad)
        sys.stderr.write(f"vss: error: out of the length range [{lim.length_min_m:g}, {lim.length_max_m:g}] m of {rig.name}: "
                         f"{which}\n")
        return 3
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

    from .common import output_file

    plot = None if args.plot == "-" else output_file(args.plot, "--plot", "workspace.png")
    npz = output_file(args.npz, "--npz", "workspace.npz") if args.npz else None
    rig = _rig(args)
    with _progress(not args.json, overall=lambda stage, fraction: fraction) as cb:
        ws = workspace_map(rig, orientation_deg=args.orientation, accel_m_s2=args.accel, angular_accel_rad_s2=args.angular_accel,
                           margin_N=args.margin, grid=args.grid, bounds=args.bounds, progress=cb)
    out = ws.summary()
    if plot is not None:
        out["plot"] = str(plot_workspace(ws, plot))
    if npz is not None:
        out["npz"] = str(ws.save_npz(npz))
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
    p = add_command(sub, "ik", "inverse kinematics: pose → cable lengths",
                    ["vss ik --pose 0.2 0.6 1.5 15 10 5", "vss ik --pose 0 0 1.5 0 0 0 --rig my_rig.yaml --json"],
                    "Exit 3 when a length is outside the rig's length range (the lengths are printed, marked).")
    _pose_arg(p)
    _common(p)
    p.set_defaults(func=cmd_ik)

    p = add_command(sub, "fk", "forward kinematics: cable lengths → pose",
                    ["vss fk --lengths 2.1224 2.1153 2.8805 3.0514 2.5667 3.0092 1.3142 1.7152 1.6180"],
                    "Nine lengths over-determine six coordinates: the pose is the least-squares fit; lengths that fit "
                    "no pose within 1 mm exit 2 naming the residual.")
    p.add_argument("--lengths", nargs="+", type=float, required=True, metavar="L", help="cable lengths [m], cable order")
    _common(p)
    p.set_defaults(func=cmd_fk)

    p = add_command(sub, "tensions", "static tension distribution at a pose (zero external wrench)",
                    ["vss tensions --pose 0.2 0.6 1.5 15 10 5 --method qp",
                     "vss tensions --pose 0.2 0.6 1.5 15 10 5 --method lower --lower 50 50 50 --json"])
    _pose_arg(p)
    p.add_argument("--method", choices=["particular", "nnls", "lower", "qp"], default="qp",
                   help="particular: eq. 11; nnls: lsqnonneg; lower: eq. 13 with --lower; qp: the bounded, continuous distribution")
    p.add_argument("--lower", nargs="+", type=float, metavar="T", help="lower cable tensions for --method lower [N] (default t_min)")
    p.add_argument("--reference", type=float, default=None, metavar="N", help="reference tension of --method qp [N] (default mid-range)")
    _common(p)
    p.set_defaults(func=cmd_tensions)

    p = add_command(sub, "feasibility", "exact static wrench feasibility and tension margin of a pose",
                    ["vss feasibility --pose 0.2 0.6 1.5 15 10 5 --margin 10"])
    _pose_arg(p)
    p.add_argument("--margin", type=float, default=0.0, metavar="N", help="required tension margin [N]")
    _common(p)
    p.set_defaults(func=cmd_feasibility)

    p = add_command(sub, "workspace", "wrench-feasible, interference-free workspace at one orientation on a grid: volume and plot",
                    ["vss workspace --orientation 0 0 0 --grid 50", "vss workspace --accel 1 --angular-accel 1 --plot ws.png --npz ws.npz",
                     "vss workspace --grid 20 --plot - --json"])
    p.add_argument("--orientation", nargs=3, type=float, default=[0.0, 0.0, 0.0], metavar=("ALPHA", "BETA", "GAMMA"),
                   help="Z-Y-X Euler angles [deg] (default 0 0 0)")
    p.add_argument("--accel", type=float, default=0.0, metavar="A",
                   help="every point must support every linear acceleration with |a_x|, |a_y|, |a_z| ≤ A [m/s²] (default 0: static)")
    p.add_argument("--angular-accel", type=float, default=0.0, metavar="B", help="… and angular acceleration |α_i| ≤ B [rad/s²] (default 0)")
    p.add_argument("--margin", type=float, default=0.0, metavar="N", help="required tension margin [N] (default 0)")
    p.add_argument("--grid", type=int, default=50, metavar="N", help="points per axis (default 50)")
    p.add_argument("--bounds", nargs=6, type=float, default=None, metavar=("XMIN", "XMAX", "YMIN", "YMAX", "ZMIN", "ZMAX"),
                   help="grid box [m] (default: the anchors' bounding box, floor to ceiling)")
    p.add_argument("--plot", default="workspace.png", metavar="PNG", help="plot file (default workspace.png; '-' for none)")
    p.add_argument("--npz", default=None, metavar="FILE", help="also save the grid arrays as numpy .npz")
    _common(p)
    p.set_defaults(func=cmd_workspace)

    p = add_command(sub, "rigs", "list the built-in rigs", ["vss rigs --json"])
    _common(p, rig=False)
    p.set_defaults(func=cmd_rigs)

    p = add_command(sub, "schema", "JSON Schema of a file format (for editors)", ["vss schema ride > ride.schema.json"])
    p.add_argument("kind", choices=["rig", "ride"], help="rig files or ride files")
    p.set_defaults(func=cmd_schema)
