"""Telemetry → a ride the VSS can fly (`motion: samples`), compiled, verified and scored.

`cue_ride(telemetry, ...)`:

1. resample the telemetry to `rate_hz` (default 100 Hz) on its own time base from 0;
2. the cueing method (`washout`, `planner.cueing.washout`, or `mpc`, `planner.cueing.mpc`)
   gives pose offsets about the neutral pose (the rig's home pose unless given);
3. **by construction inside the workspace**: each pose coordinate's excursion is scaled into
   `box_fraction` of the feasible box about the neutral pose (`planner.cueing.workspace_box`);
4. the ride (`vss-ride/1`: the neutral pose, then one `motion: samples` item, authored timing,
   cue time = vehicle time) is compiled by `planner.pipeline.compile_ride`; if it is
   infeasible (cable speed, acceleration or jerk, tensions, the rider envelope and onset, a safe
   stop, the dose: whatever the planner's checks find) the whole cue is scaled down (by 0.8, or by
   the inverse of the stretch the error reports if that is smaller, at most to 0.3 a step) and
   compiled again, until it passes (the motion is checked with the planner's own checks first,
   `precheck`, and scaled by 0.95 × limit / value of the proportional violations). The last resort, scale 0, is the neutral pose held: a cued
   run never fails for infeasibility, and what it returns passed the independent verification;
5. the scorecard (`planner.cueing.scorecard`) of the track against the telemetry, and the two
   Imu signals for the track file (`TrackBundle.cue`).

Deterministic: the same telemetry, options and rig give the same ride and track.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from ..base.errors import InfeasibleError
from ..model.bundle import CueTrack
from ..model.ride import RideFile, ride_from_document
from .mpc import MpcParams
from .telemetry import Telemetry
from .washout import WashoutParams, washout

#: Decimals the samples are written with, metres and degrees (README: the spline interpolates,
#: so quantisation noise ε becomes jerk of about 30 ε rate³, and acceleration that differences
#: of the velocities do not follow: at 1e-7 m and 1e-6°, a cue of constant telemetry, its MPC's
#: 1 mm of heave drift at 100 Hz, failed the verifier's acceleration consistency, 1.12e-3 against
#: 1.01e-3 m/s²; at 1e-9 m it verifies).
DECIMALS_M, DECIMALS_DEG = 9, 8
SHRINK = 0.8
SHRINK_MIN = 0.3
MAX_TRIES = 16
#: Below this overall scale the cue is dropped for the held neutral pose.
SCALE_FLOOR = 0.02


@dataclass(frozen=True)
class CueOptions:
    """How a run is cued: method, sample rate of the ride's poses [Hz], the track's output rate
    [Hz], the neutral pose [x, y, z m, alpha, beta, gamma deg] (None: the rig's home pose), the
    share of the feasible box a cue may use [1], the rig, and the washout and MPC parameters."""

    method: str = "washout"
    rate_hz: float = 100.0
    output_rate_hz: float = 1000.0
    neutral_deg: tuple[float, ...] | None = None
    box_fraction: float = 0.8
    rig: str = "williams2007"
    washout: WashoutParams = field(default_factory=WashoutParams)
    mpc: MpcParams = field(default_factory=MpcParams)

    def method_params(self) -> dict:
        return (self.washout if self.method == "washout" else self.mpc).to_dict()


@dataclass(frozen=True, eq=False)
class CueResult:
    """The ride, its compiled track (with `bundle.cue`), the overall scale that passed, every
    try's scale and outcome, and the feasible box [m, rad]."""

    ride: RideFile
    compiled: Any
    scale: float
    tries: tuple[dict, ...]
    box: np.ndarray

    @property
    def scorecard(self) -> dict:
        return self.compiled.bundle.cue.scorecard


#: The cueing methods.
METHODS = ("washout", "mpc")


def offsets_for(tel: Telemetry, opts: CueOptions, rig, box: np.ndarray) -> tuple[np.ndarray, dict]:
    """(N, 6) pose offsets [m, deg] of the cueing method at the telemetry's uniform rate, and
    the method's statistics (MPC: per-step solve times)."""
    if opts.method == "washout":
        return washout(tel, opts.washout).offsets_deg(), {}
    if opts.method == "mpc":
        from ..trajectory.rider import RiderLimits
        from .mpc import mpc_cue

        ch, stats = mpc_cue(tel, box=box, box_fraction=opts.box_fraction, rider=RiderLimits.from_safety(rig.file.safety, rig.gravity),
                            params=opts.mpc)
        return ch.offsets_deg(), stats
    from ..base.errors import InputError

    raise InputError(f"unknown cueing method {opts.method!r} (this planner has: {', '.join(METHODS)})", location="method")


def boxed(offsets: np.ndarray, box: np.ndarray, fraction: float) -> np.ndarray:
    """Each coordinate's offsets scaled so that its largest |offset| is at most `fraction` of the box (6,) [m, rad]."""
    half = fraction * np.concatenate([box[:3], np.rad2deg(box[3:])])
    peak = np.abs(offsets).max(axis=0)
    return offsets * np.minimum(1.0, half / np.maximum(peak, 1e-300))


def ride_document(name: str, neutral_deg, offsets: np.ndarray, *, rate_hz: float, output_rate_hz: float, rig: str,
                  description: str) -> dict:
    q = np.concatenate([np.round(offsets[:, :3], DECIMALS_M), np.round(offsets[:, 3:], DECIMALS_DEG)], axis=1)
    q[0] = 0.0
    q = q + 0.0  # no negative zeros in the file
    return {"format": "vss-ride/1", "name": name, "description": description, "rig": rig, "output_rate_hz": output_rate_hz,
            "keyframes": [{"pose": [float(v) for v in neutral_deg]},
                          {"motion": "samples", "rate_hz": rate_hz, "poses": q.tolist(), "label": "motion cue"}]}


#: Checks whose worst value grows about in proportion to the cue's amplitude (value / limit
#: then says how much smaller the cue must be); for the others the cue shrinks by SHRINK.
PROPORTIONAL = ("cable_speed_max_m_s", "cable_accel_max_m_s2", "cable_jerk_max_m_s3", "tension_rate_max_N_s", "rider onset")


def shrink_for(problems) -> float:
    """The factor a cue is scaled by after these violations: 0.95 × limit / value over the
    proportional ones (SHRINK otherwise), within [SHRINK_MIN, SHRINK]."""
    ratios = [0.95 * v.limit / v.value for v in problems if v.constraint.startswith(PROPORTIONAL) and v.value > 0]
    return float(np.clip(min(ratios, default=SHRINK), SHRINK_MIN, SHRINK))


def precheck(ride: RideFile, rig) -> list:
    """The violations the planner finds in the ride's sampled motion (`pipeline.checks.authored_violations`,
    as `compile_ride` checks it); raises InfeasibleError for what no timing can fix."""
    from ..physics.transforms import poses_from_poses_deg, rotations_from_euler_zyx
    from ..pipeline.checks import authored_violations
    from ..pipeline.context import Context, Place
    from ..pipeline.segments import samples_path

    q = poses_from_poses_deg(np.array(ride.keyframes[0].pose, dtype=float))
    path = samples_path(ride.keyframes[1], q[:3], rotations_from_euler_zyx(q[3:]))
    ctx = Context(rig, rig.limits, ride.planning)
    return authored_violations(ctx, path, Place(0, (1,), 0.0))


def cue_ride(tel: Telemetry, *, name: str = "cue", options: CueOptions = CueOptions(), threads: int | None = 1, progress=None,
             rig=None) -> CueResult:
    """A verified, scored ride from telemetry (module docstring); `rig` (a loaded `Rig`) instead
    of `options.rig`'s."""
    from ..pipeline.compile import compile_ride
    from ..rigs.loading import load_rig

    rig = rig if rig is not None else load_rig(options.rig)
    from ..physics.transforms import poses_deg_from_poses

    neutral = np.array(options.neutral_deg if options.neutral_deg is not None else poses_deg_from_poses(rig.home_pose), dtype=float)
    u = tel.resampled(options.rate_hz)
    from .workspace_box import workspace_box

    margin = RideFile.model_fields["planning"].default_factory().tension_margin_N
    box = workspace_box(rig, np.concatenate([neutral[:3], np.deg2rad(neutral[3:])]), margin=margin)
    raw, stats = offsets_for(u, options, rig, box)
    base = boxed(raw, box, options.box_fraction)
    scale, tries = 1.0, []
    desc = f"Motion cue ({options.method}) of {tel.source or 'telemetry'}, {u.duration:.2f} s at {options.rate_hz:g} Hz"
    while True:
        s = scale if scale >= SCALE_FLOOR and len(tries) < MAX_TRIES else 0.0
        doc = ride_document(name, neutral, base * s, rate_hz=options.rate_hz, output_rate_hz=options.output_rate_hz, rig=options.rig,
                            description=f"{desc}, scale {s:.4f}")
        ride = ride_from_document(doc)
        try:
            problems = precheck(ride, rig)  # the planner's own checks of the motion, without the search for a stretch
            if not problems:
                compiled = compile_ride(ride, rig=rig, threads=threads, progress=progress)
        except InfeasibleError as exc:
            if s == 0.0:
                raise
            rep = exc.report or {}
            tries.append({"scale": s, "ok": False, "check": rep.get("constraint") or rep.get("error"), "message": str(exc)[:300]})
            scale = s * SHRINK
            continue
        if problems:
            tries.append({"scale": s, "ok": False, "check": problems[0].constraint, "message": str(problems[0])})
            scale = s * shrink_for(problems)
            continue
        tries.append({"scale": s, "ok": True})
        break
    cue = cue_track(compiled, tel, neutral, options, scale=s, tries=tries, box=box, stats=stats)
    compiled = replace(compiled, bundle=replace(compiled.bundle, cue=cue))
    return CueResult(ride=ride, compiled=compiled, scale=s, tries=tuple(tries), box=box)


def cue_track(compiled, tel: Telemetry, neutral_deg, options: CueOptions, *, scale: float, tries, box, stats=None) -> CueTrack:
    """The vehicle and rider signals at the track's times and the scorecard."""
    from ..base.units import G0
    from ..export.scene import rider_g
    from ..physics.transforms import quaternions_from_rotations, rotations_from_quaternions
    from .scorecard import scorecard, static_volume, workspace_usage
    from .telemetry import rotations_from_attitudes

    track, rig = compiled.track, compiled.rig
    t = track.t
    own = tel.t - tel.t[0]
    at = lambda x: np.stack([np.interp(t, own, x[:, j]) for j in range(x.shape[1])], axis=-1)  # noqa: E731
    vf, vw = at(tel.specific_force), at(tel.angular_velocity)
    vq = None if tel.attitude is None else quaternions_from_rotations(rotations_from_attitudes(at(np.unwrap(tel.attitude, axis=0))))
    rf = rider_g(track, rig) * G0
    R = rotations_from_quaternions(track.q)
    rw = np.einsum("kji,kj->ki", R, track.omega)
    margin = compiled.ride.planning.tension_margin_N
    ws = workspace_usage(rig, track, neutral_deg, static_volume_m3=static_volume(rig, neutral_deg, margin))
    card = scorecard(rate_hz=track.rate_hz, vehicle_f=vf, vehicle_w=vw, rider_f=rf, rider_w=rw, gravity=rig.gravity, workspace=ws)
    card["scale"] = scale
    card["tries"] = [{k: v for k, v in x.items() if k != "message"} for x in tries]
    card["box_half_extents"] = {"position_m": box[:3].tolist(), "angle_deg": np.rad2deg(box[3:]).tolist()}
    card["duration_s"] = float(t[-1])
    card["method"] = options.method
    if stats:
        card[options.method] = stats
    params = {"method": options.method, "rate_hz": options.rate_hz, "box_fraction": options.box_fraction, **options.method_params()}
    return CueTrack(vehicle_f=vf, vehicle_w=vw, vehicle_q=vq, rider_f=rf, rider_w=rw, method=options.method, params=params, scorecard=card)
