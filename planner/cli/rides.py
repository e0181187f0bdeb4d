"""`vss compile | verify | plot`: ride commands of the CLI (registered by planner.cli)."""

from __future__ import annotations

import json
from pathlib import Path

from .common import CLI_MEMORY_BYTES, _console, _print_json, _progress, add_command, output_dir, output_file, start_time_ns


def _write_report(path: Path, doc: dict) -> None:
    from ..export import write_atomic

    write_atomic(path, json.dumps(doc, indent=2, default=str).encode())


def cmd_compile(args) -> int:
    from ..base.errors import VssError
    from ..export import write_bundle
    from ..model.ride import load_ride
    from ..pipeline import compile_ride
    from .batch import is_batch, run_batch

    start = start_time_ns(args.start_time)
    if is_batch(args):
        return run_batch(args, start)
    output = output_file(args.output, "-o", "track.mcap")
    report_path = output_file(args.report, "--report", "report.json") if args.report else None
    ride = load_ride(args.ride[0])
    cache = None
    if args.cache:
        from ..base.cache import ContentCache

        cache = ContentCache.from_env(args.cache, memory_bytes=CLI_MEMORY_BYTES)
    try:
        with _progress(not args.quiet) as cb:
            compiled = compile_ride(ride, progress=cb, threads=args.threads, cache=cache, processes=args.parallel == "processes")
            cb("export", 0.0)
            out = write_bundle(compiled.bundle, output, start_time_ns=start, threads=args.threads, cache=cache)
    except VssError as exc:
        if report_path:
            _write_report(report_path, exc.to_dict())
        raise
    summary = compiled.summary() | {"output": str(out), "bytes": out.stat().st_size, "timings_s": compiled.timings_s}
    if cache is not None:
        summary["cache"] = {k: cache.stats()[k] for k in ("hits", "misses")}
    if report_path:
        _write_report(report_path, summary | {"verification": compiled.verification})
    if args.json:
        _print_json(summary)
    elif not args.quiet:
        c = _console()
        c.print(f"[bold green]verified[/] {ride.name}: {compiled.duration:.3f} s, {compiled.track.n_samples} samples → {out}")
        for s in compiled.segments:
            d = s.describe()
            c.print(f"  segment {d['segment']:>3} {d['kind']:<6} keyframes {d['keyframes']} {d['timing']:<8} {d['duration_s']:8.3f} s")
    return 0


def _given_rig_and_limits(args) -> tuple[dict | None, dict | None]:
    """`vss verify --rig/--limits`: the rig document and limits to check against instead of the
    file's (needed for a file whose `vss` metadata a rosbag2 tool dropped)."""
    if args.rig is None and args.limits is None:
        return None, None
    from ..base.documents import parse_document, read_text
    from ..base.errors import InputError
    from ..model.limits import LimitsOverride
    from ..rigs.loading import load_rig

    if args.rig is None:
        raise InputError("--limits needs --rig (the limits apply to a rig)")
    rig = load_rig(args.rig)
    limits = None
    if args.limits:
        doc = parse_document(read_text(args.limits, what="limits file"), source=args.limits)
        doc = doc.get("limits", doc) if isinstance(doc, dict) else doc
        if not isinstance(doc, dict):
            raise InputError(f"{args.limits}: a mapping of limit keys (as in a rig file's `limits`)")
        from pydantic import ValidationError

        from ..base.errors import format_pydantic_errors

        try:
            override = LimitsOverride.model_validate(doc)
        except ValidationError as exc:
            raise format_pydantic_errors(exc, "limits", model=LimitsOverride) from None
        limits = rig.limits.with_overrides(override).to_dict()
    return rig.to_json_dict(), limits


def cmd_verify(args) -> int:
    from ..export import verify_mcap

    rig_doc, limits = _given_rig_and_limits(args)
    rep = verify_mcap(args.file, rig_doc=rig_doc, limits=limits, processes=True)
    if args.json:
        _print_json(rep)
    else:
        c = _console()
        for ch in rep["checks"]:
            mark = "[green]ok[/]" if ch["ok"] else "[red]FAIL[/]"
            if not ch["enforced"]:
                mark = "[yellow]info[/]"
            c.print(f"{mark:>14} {ch['message']}")
        c.print("[bold green]verified[/]" if rep["ok"] else "[bold red]verification FAILED[/]")
    return 0 if rep["ok"] else 3


def cmd_plot(args) -> int:
    from ..tools.plot import plot_track

    out_dir = output_dir(args.output, "-o")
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
            compiled = compile_ride(ride, progress=cb, processes=True)
        track, rig, title, names = compiled.track, compiled.rig, ride.name, compiled.bundle.cable_names
    files = plot_track(track, rig, out_dir, title=title, cable_names=names)
    if args.json:
        _print_json({"files": [str(f) for f in files]})
    elif not args.quiet:
        for f in files:
            print(f)
    return 0


def register(sub) -> None:
    p = add_command(sub, "compile", "ride file → verified MCAP track (exit 0 only when verified)",
                    ["vss compile rides/car_chicane.yaml -o out/car_chicane.mcap --report out/report.json",
                     "vss compile ride.yaml -o track.mcap --start-time 2026-01-01T00:00:00Z   # stamps from a fixed instant",
                     "vss compile ride.yaml -o track.mcap --quiet --json",
                     "vss compile rides/*.yaml -o out/            # a batch: out/<ride stem>.mcap, in parallel processes",
                     "vss compile ride.yaml -o track.mcap --cache ~/.cache/vss   # after an edit, replan only what changed"],
                    "An infeasible ride exits 3 and writes no track (with --report, a JSON report naming the segment, "
                    "keyframe, cable, constraint, value, limit and time). Missing directories of -o and --report are created. "
                    "Several rides, or -o ending in '/', compile as a batch: each ride to OUTDIR/<stem>.mcap (reports "
                    "to --report DIR/<stem>.json), in --jobs processes; a line per ride, a summary line, exit 0 only if "
                    "every ride verified (else the largest code of the failed rides).")
    p.add_argument("ride", nargs="+", help="ride file(s) (YAML or JSON)")
    p.add_argument("-o", "--output", required=True, metavar="MCAP|DIR", help="the track file to write (a directory for a batch)")
    p.add_argument("--report", metavar="JSON|DIR", help="write the verification (or infeasibility) report as JSON here "
                                                          "(a directory for a batch)")
    p.add_argument("--jobs", "-j", type=int, default=None, metavar="N",
                   help="a batch's worker processes (default: one per core, at most one per ride)")
    p.add_argument("--start-time", metavar="T", default=None,
                   help="ride time 0 on the file's clock: seconds since 1970-01-01 UTC or an ISO 8601 time with a zone "
                        "(default 0; for players that read time 0 as 'no time yet'; the file stays deterministic)")
    p.add_argument("--quiet", action="store_true", help="no progress bar, no summary")
    p.add_argument("--json", action="store_true", help="summary as JSON on stdout")
    p.add_argument("--threads", type=int, default=None, metavar="N",
                   help="threads to plan and verify with (default $VSS_THREADS, else 2; in a batch, the cores per "
                        "process; the track is the same for any N)")
    p.add_argument("--parallel", choices=("processes", "threads"), default="processes",
                   help="what the N share the work as: processes forked from this one (default, on Linux: the planned "
                        "moves' timing and the verification are mostly Python, which threads take turns at) or threads "
                        "(always in a batch, with --cache and off Linux); the track is the same")
    p.add_argument("--cache", default=None, metavar="DIR",
                   help="keep the planned segments, the verification's blocks and the track's chunks in DIR (content-addressed, "
                        "at most $VSS_CACHE_BYTES, default 512 MiB, least recently used out): a recompile replans, "
                        "verifies and encodes only what an edit reaches; the track is byte-identical to one without; a "
                        "batch's processes share DIR")
    p.set_defaults(func=cmd_compile)

    p = add_command(sub, "verify", "re-verify an MCAP track from its own contents (exit 3 if it fails)",
                    ["vss verify out/car_chicane.mcap", "vss verify bag/track_0.mcap --rig williams2007 --limits limits.yaml"],
                    "A file rewritten by rosbag2 tools (ros2 bag convert, ...) has lost the `vss` metadata and the "
                    "attachments: give the rig it was made for with --rig, and with --limits the limits the ride used if "
                    "they differ from the rig's. --rig also checks any track against another rig.")
    p.add_argument("file", help="the track file (.mcap)")
    p.add_argument("--rig", default=None, metavar="NAME|FILE", help="check against this rig (and its limits) instead of the file's")
    p.add_argument("--limits", default=None, metavar="FILE",
                   help="YAML/JSON limit keys (as in a rig file's `limits`, any subset) over the --rig's own")
    p.add_argument("--json", action="store_true", help="the verification report as JSON on stdout")
    p.set_defaults(func=cmd_verify)

    p = add_command(sub, "plot", "PNG plots (paper Fig. 7a–e, speeds, accelerations, margins) of a ride or track",
                    ["vss plot rides/paper_5_3_sine.yaml -o out/plots", "vss plot out/car_chicane.mcap -o out/plots --json"])
    p.add_argument("source", help="ride file (compiled first) or .mcap track")
    p.add_argument("-o", "--output", required=True, metavar="DIR", help="directory for the PNG files (created if missing)")
    p.add_argument("--quiet", action="store_true", help="no progress bar, no list of files")
    p.add_argument("--json", action="store_true", help="the list of files as JSON on stdout")
    p.set_defaults(func=cmd_plot)
