"""`vss cue`: vehicle telemetry → a ride (and optionally its verified, scored track)."""

from __future__ import annotations

import json
from pathlib import Path

from .common import _console, _print_json, _progress, add_command, output_file, start_time_ns


def cmd_cue(args) -> int:
    from ..base.errors import InputError
    from ..cueing import CueOptions, cue_ride, telemetry_from_csv, telemetry_from_mcap
    from ..cueing.ride_text import ride_text
    from ..export import write_atomic, write_bundle

    ride_out = output_file(args.output, "-o", "ride.yaml")
    track_out = output_file(args.compile, "--compile", "track.mcap") if args.compile else None
    card_out = output_file(args.scorecard, "--scorecard", "scorecard.json") if args.scorecard else None
    plot_out = output_file(args.plot, "--plot", "cue.png") if args.plot else None
    start = start_time_ns(args.start_time)
    src = Path(args.telemetry)
    if src.suffix.lower() == ".mcap":
        tel = telemetry_from_mcap(src, topic=args.topic)
    elif args.topic:
        raise InputError("--topic names a topic of an MCAP file; this telemetry is CSV", location="--topic")
    else:
        tel = telemetry_from_csv(src)
    opts = CueOptions(method=args.method, rate_hz=args.rate, output_rate_hz=args.output_rate, rig=args.rig)
    with _progress(not args.quiet) as cb:
        res = cue_ride(tel, name=args.name or src.stem, options=opts, threads=args.threads, progress=cb)
        cb("export", 0.0)
        write_atomic(ride_out, ride_text(res.ride.model_dump(mode="json", exclude_defaults=True) | {"format": "vss-ride/1"},
                                         json_=ride_out.suffix.lower() == ".json").encode())
        out = write_bundle(res.compiled.bundle, track_out, start_time_ns=start) if track_out else None
    card = res.scorecard
    if card_out:
        write_atomic(card_out, json.dumps(card, indent=2, sort_keys=True).encode())
    if plot_out:
        from ..cueing.plot import plot_cue

        plot_cue(res.compiled, plot_out, title=res.ride.name)
    summary = {"ride": str(ride_out), "track": None if out is None else str(out), "scale": res.scale, "tries": len(res.tries),
               "duration_s": res.compiled.duration, "scorecard": card}
    if args.json:
        _print_json(summary)
    elif not args.quiet:
        c = _console()
        c.print(f"[bold green]verified[/] cue of {tel.source}: {res.compiled.duration:.2f} s at scale {res.scale:.3f} "
                f"({len(res.tries)} tr{'y' if len(res.tries) == 1 else 'ies'}) → {ride_out}" + (f", {out}" if out else ""))
        for ax in "xyz":
            s = card["specific_force"][ax]
            r = "—" if s["correlation"] is None else f"{s['correlation']:.2f}"
            c.print(f"  f{ax}: RMSE {s['rmse']:.3f} m/s², r {r}, false cues {s['false_cues']['count']} "
                    f"({s['false_cues']['seconds']:.2f} s), MSDV {s['msdv_m_s15']['rider']:.2f} m/s^1.5")
        if "mpc" in card:
            m = card["mpc"]
            c.print(f"  MPC: {m['steps']} steps of {m['step_s'] * 1e3:.0f} ms, solve median {m['solve_s_median'] * 1e3:.1f} ms, "
                    f"p99 {m['solve_s_p99'] * 1e3:.1f} ms ({'real-time' if m['realtime'] else 'not real-time'})")
    return 0


def register(sub) -> None:
    p = add_command(sub, "cue", "vehicle telemetry (CSV or MCAP Imu) → a ride the VSS can fly, verified, with a cueing scorecard",
                    ["vss cue rides/telemetry/car_lap.csv -o out/car_lap_cue.yaml --compile out/car_lap_cue.mcap --scorecard out/card.json",
                     "vss cue flight.mcap --topic /imu -o cue.yaml --json"],
                    "The classical washout or model-predictive cueing (README 'Motion cueing'), inside the rig's workspace and "
                    "scaled down until the "
                    "planner's checks and the independent verification pass: a cued run never fails for infeasibility. Cue time "
                    "is vehicle time (nothing is stretched). The ride has one `motion: samples` item.")
    p.add_argument("telemetry", help="telemetry: .csv (documented columns) or .mcap (sensor_msgs/msg/Imu)")
    p.add_argument("-o", "--output", required=True, metavar="RIDE", help="the ride file to write (.yaml, or .json)")
    p.add_argument("--method", choices=("washout", "mpc"), default="washout",
                   help="cueing method: washout (classical, Reid & Nahon) or mpc (receding-horizon QP, CasADi); default washout")
    p.add_argument("--topic", default=None, help="the Imu topic of an MCAP (default: its only Imu topic)")
    p.add_argument("--compile", default=None, metavar="MCAP", help="also write the verified track, with /vss/cue/vehicle and /vss/cue/rider")
    p.add_argument("--scorecard", default=None, metavar="JSON", help="write the scorecard as JSON here")
    p.add_argument("--plot", default=None, metavar="PNG", help="plot vehicle vs rider specific force and angular velocity per axis")
    p.add_argument("--name", default=None, help="the ride's name (default: the telemetry file's stem)")
    p.add_argument("--rig", default="williams2007", metavar="NAME|FILE", help="rig (default williams2007)")
    p.add_argument("--rate", type=float, default=100.0, metavar="HZ", help="sample rate of the ride's poses (default 100)")
    p.add_argument("--output-rate", type=float, default=1000.0, metavar="HZ", help="the track's output rate (default 1000)")
    p.add_argument("--start-time", metavar="T", default=None, help="ride time 0 on the track file's clock (as for vss compile)")
    p.add_argument("--threads", type=int, default=None, metavar="N", help="threads to plan and verify with")
    p.add_argument("--quiet", action="store_true", help="no progress bar, no summary")
    p.add_argument("--json", action="store_true", help="summary and scorecard as JSON on stdout")
    p.set_defaults(func=cmd_cue)
