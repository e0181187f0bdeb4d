"""`vss compile | verify | plot`: ride commands of the CLI (registered by planner.cli)."""

from __future__ import annotations

import json
from pathlib import Path

from .common import _print_json, _progress


def cmd_compile(args) -> int:
    from ..base.errors import VssError
    from ..export import write_bundle
    from ..model.ride import load_ride
    from ..pipeline import compile_ride

    ride = load_ride(args.ride)
    report_path = Path(args.report) if args.report else None
    try:
        with _progress(not args.quiet) as cb:
            compiled = compile_ride(ride, progress=cb, threads=args.threads)
            cb("export", 0.0)
            out = write_bundle(compiled.bundle, args.output)
    except VssError as exc:
        if report_path:
            report_path.write_text(json.dumps(exc.to_dict(), indent=2, default=str))
        raise
    summary = compiled.summary() | {"output": str(out), "bytes": out.stat().st_size, "timings_s": compiled.timings_s}
    if report_path:
        report_path.write_text(json.dumps(summary | {"verification": compiled.verification}, indent=2, default=str))
    if args.json:
        _print_json(summary)
    elif not args.quiet:
        from rich.console import Console

        c = Console()
        c.print(f"[bold green]verified[/] {ride.name}: {compiled.duration:.3f} s, {compiled.track.n_samples} samples → {out}")
        for s in compiled.segments:
            d = s.describe()
            c.print(f"  segment {d['segment']:>3} {d['kind']:<6} keyframes {d['keyframes']} {d['timing']:<8} {d['duration_s']:8.3f} s")
    return 0


def cmd_verify(args) -> int:
    from ..export import verify_mcap

    rep = verify_mcap(args.file)
    if args.json:
        _print_json(rep)
    else:
        from rich.console import Console

        c = Console()
        for ch in rep["checks"]:
            mark = "[green]ok[/]" if ch["ok"] else "[red]FAIL[/]"
            if not ch["enforced"]:
                mark = "[yellow]info[/]"
            c.print(f"{mark:>14} {ch['message']}")
        c.print("[bold green]verified[/]" if rep["ok"] else "[bold red]verification FAILED[/]")
    return 0 if rep["ok"] else 3


def cmd_plot(args) -> int:
    from ..tools.plot import plot_track

    src = Path(args.source)
    if src.suffix == ".mcap":
        from ..export import read_bundle
        from ..rigs.loading import rig_from_document

        bundle = read_bundle(src)
        track, rig = bundle.track, rig_from_document(bundle.rig_doc, home_interference=False)
        title, names = src.stem, bundle.cable_names
    else:
        from ..model.ride import load_ride
        from ..pipeline import compile_ride

        ride = load_ride(src)
        with _progress(not args.quiet) as cb:
            compiled = compile_ride(ride, progress=cb)
        track, rig, title, names = compiled.track, compiled.rig, ride.name, compiled.bundle.cable_names
    files = plot_track(track, rig, args.output, title=title, cable_names=names)
    if args.json:
        _print_json({"files": [str(f) for f in files]})
    elif not args.quiet:
        for f in files:
            print(f)
    return 0


def register(sub) -> None:
    p = sub.add_parser("compile", help="ride file → verified MCAP track (exit 0 only when verified)")
    p.add_argument("ride", help="ride file (YAML or JSON)")
    p.add_argument("-o", "--output", required=True, help="output .mcap")
    p.add_argument("--report", help="write the verification (or infeasibility) report as JSON here")
    p.add_argument("--quiet", action="store_true", help="no progress bar, no summary")
    p.add_argument("--json", action="store_true", help="summary as JSON on stdout")
    p.add_argument("--threads", type=int, default=None, metavar="N",
                   help="threads to plan and verify with (default $VSS_THREADS, else 2; the track is the same for any N)")
    p.set_defaults(func=cmd_compile)

    p = sub.add_parser("verify", help="re-verify an MCAP track from its own contents")
    p.add_argument("file")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=cmd_verify)

    p = sub.add_parser("plot", help="PNG plots (paper Fig. 7a–e, speeds, accelerations, margins) of a ride or track")
    p.add_argument("source", help="ride file or .mcap")
    p.add_argument("-o", "--output", required=True, help="output directory")
    p.add_argument("--quiet", action="store_true")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=cmd_plot)
