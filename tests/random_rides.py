"""A seeded generator of random rides on the paper rig, as a new user would write them.

Keyframes are reachable and statically wrench-feasible with at least MARGIN_N of tension
margin: positions x, y in ±0.4 m, z in 1.05–1.9 m, angles within ±12°. Kinds:

- "spline": 5–12 untimed spline keyframes, a few with holds or stops;
- "ptp": untimed keyframes, every move point-to-point;
- "sine": a start pose, a canned sine motion, a final pose;
- "authored": every keyframe timed at a generous pace (`pace` × the TOPP-RA optimum of the
  same path, at least 2).

`random_rig` makes rigs nobody tuned for them: the paper rig scaled, its anchors moved apart
(cables that shared an anchor become a pair that can touch), other masses, CGs and limits.
"""

from __future__ import annotations

import functools

import numpy as np

#: Keyframes hold the platform at rest with at least this tension margin [N].
MARGIN_N = 100.0
POS_X = (-0.4, 0.4)
POS_Y = (-0.4, 0.4)
POS_Z = (1.05, 1.9)
ANGLE_DEG = 12.0
KINDS = ("spline", "ptp", "sine", "authored")


def feasible_pose(rig, rng: np.random.Generator, margin: float = MARGIN_N, tries: int = 200) -> list[float]:
    """A random pose [x, y, z m, α, β, γ deg] in the box, statically feasible with `margin`."""
    from planner.physics.feasibility import static_tension_margins
    from planner.physics.transforms import poses_from_poses_deg, transforms_from_poses

    lim = rig.limits
    for _ in range(tries):
        pose = [rng.uniform(*POS_X), rng.uniform(*POS_Y), rng.uniform(*POS_Z), *rng.uniform(-ANGLE_DEG, ANGLE_DEG, 3)]
        T = transforms_from_poses(poses_from_poses_deg(np.array(pose)))
        if float(static_tension_margins(rig, T, lim.tension_min_N, lim.tension_max_N)) >= margin:
            return [round(float(v), 4) for v in pose]
    raise RuntimeError("no feasible pose found")


def random_ride(rig, seed: int, kind: str | None = None, *, rate_hz: float = 200.0, n: tuple[int, int] = (5, 12)) -> dict:
    """A ride document of `kind` (default: chosen by the seed), deterministic in `seed`."""
    rng = np.random.default_rng(seed)
    kind = kind or KINDS[int(rng.integers(len(KINDS)))]
    count = int(rng.integers(n[0], n[1] + 1))
    doc = {"format": "vss-ride/1", "name": f"random-{kind}-{seed}", "rig": "williams2007", "output_rate_hz": rate_hz}
    if kind == "sine":
        start = feasible_pose(rig, rng)
        amp = [*rng.uniform(0.0, 0.12, 3), *rng.uniform(0.0, 5.0, 3)]
        omega = list(rng.uniform(0.3, 2.5, 6))
        doc["keyframes"] = [{"pose": start}, {"motion": "sine", "duration": float(rng.uniform(4, 10)), "amplitude": amp,
                                              "omega_rad_s": omega, "ramp": 1.0}, {"pose": feasible_pose(rig, rng)}]
        return doc
    kfs = [{"pose": feasible_pose(rig, rng)}]
    for i in range(1, count):
        kf: dict = {"pose": feasible_pose(rig, rng)}
        if kind == "ptp":
            kf["interpolation"] = "ptp"
        elif kind == "spline" and i < count - 1:
            r = rng.uniform()
            if r < 0.15:
                kf["hold"] = float(round(rng.uniform(0.2, 1.5), 2))
            elif r < 0.3:
                kf["stop"] = True
        kfs.append(kf)
    doc["keyframes"] = kfs
    return doc


def authored_at_pace(rig, seed: int, pace: float = 2.5, *, rate_hz: float = 200.0) -> dict:
    """A spline ride (no stops) whose keyframes are all timed at `pace` × the TOPP-RA optimum
    of the same path (the planner's own untimed path through them)."""
    from planner.model.ride import ride_from_document
    from planner.pipeline.segments import build_segments

    doc = random_ride(rig, seed, "spline", rate_hz=rate_hz)
    doc["keyframes"] = [{"pose": k["pose"]} for k in doc["keyframes"]]
    ride = ride_from_document(doc)
    seg = build_segments(ride, rig, rig.limits)[0]
    # knots of the untimed path are chord lengths: time each keyframe at its share of the path
    knots = seg.path.knots
    total = pace * seg.optimal_duration
    t = knots / knots[-1] * total
    for k, tk in zip(doc["keyframes"][1:], t[1:]):
        k["t"] = round(float(tk), 3)
    return doc


def any_ride(rig, seed: int, *, rate_hz: float | None = None) -> dict:
    """A ride over every option of the ride format, deterministic in `seed`, as an author who
    reads the schema might write it: tightened limits, planning options (margins, fractions,
    coarse grids, the stretch of authored segments), transitions from and to home, sine and
    sampled motions, runs with keyframe times (some too early), holds, stops, PTP moves, and now
    and then a pose anywhere in a larger box (maybe unreachable or outside the workspace). Not
    every one can be compiled; each either verifies or is refused naming its place."""
    rng = np.random.default_rng(seed)
    rate = rate_hz if rate_hz is not None else float(rng.choice([100.0, 250.0, 333.3, 500.0, 1000.0]))
    doc: dict = {"format": "vss-ride/1", "name": f"random-any-{seed}", "rig": "williams2007", "output_rate_hz": rate}
    if rng.uniform() < 0.4:
        ranges = (("cable_speed_max_m_s", 0.2, 1.0), ("cable_accel_max_m_s2", 0.5, 4.0), ("cable_jerk_max_m_s3", 2.0, 40.0),
                  ("tension_rate_max_N_s", 2000.0, 40000.0))
        doc["limits"] = {k: round(float(rng.uniform(lo, hi)), 3) for k, lo, hi in ranges if rng.uniform() < 0.5}
    planning: dict = {}
    if rng.uniform() < 0.6:
        for key, draw in (("tension_margin_N", lambda: float(rng.choice([0.0, 5.0, 50.0]))), ("limit_fraction", lambda: float(rng.uniform(0.6, 1.0))),
                          ("jerk_fraction", lambda: float(rng.uniform(0.6, 1.0)))):
            if rng.uniform() < 0.5:
                planning[key] = draw()
        if rng.uniform() < 0.3:
            planning["grid_points"] = int(rng.integers(20, 200))
        if rng.uniform() < 0.8:
            planning["stretch_infeasible"] = True
    if rng.uniform() < 0.3:
        planning |= {"limit_fraction": 1.0, "jerk_fraction": 1.0}
    if planning:
        doc["planning"] = planning
    if rng.uniform() < 0.3:
        doc["transitions"] = {"from_home": bool(rng.uniform() < 0.5), "to_home": bool(rng.uniform() < 0.5)}
    wild = rng.uniform() < 0.3

    def pose() -> list[float]:
        if wild and rng.uniform() < 0.15:
            return [round(float(v), 4) for v in [*rng.uniform(-1.2, 1.2, 2), rng.uniform(0.3, 2.6), *rng.uniform(-35, 35, 3)]]
        return feasible_pose(rig, rng, margin=float(rng.choice([5.0, 30.0, MARGIN_N])))

    kfs: list[dict] = [{"pose": pose()}]
    t = 0.0
    timed = rng.uniform() < 0.25
    if timed:
        kfs[0]["t"] = 0.0
    for _ in range(int(rng.integers(1, 9))):
        r = rng.uniform()
        if r < 0.12:
            d = float(rng.uniform(1.0, 6.0))
            kfs.append({"motion": "sine", "duration": d, "ramp": float(rng.uniform(0.1, d / 2)),
                        "amplitude": [round(float(a), 4) for a in (*rng.uniform(0, 0.06, 3), *rng.uniform(0, 4, 3))],
                        "omega_rad_s": [round(float(w), 3) for w in rng.uniform(0.2, 4.0, 6)],
                        "phase_deg": [round(float(p), 2) for p in rng.uniform(-180, 180, 6)]})
            t += d
        elif r < 0.2:
            hz = float(rng.choice([10.0, 50.0, 100.0]))
            tt = np.arange(int(rng.integers(int(hz) + 2, int(6 * hz)))) / hz
            amp, w = np.array([*rng.uniform(0, 0.05, 3), *rng.uniform(0, 3, 3)]), rng.uniform(0.3, 3.0, 6)
            poses = ((np.sin(np.pi * tt / tt[-1]) ** 2)[:, None] * amp * np.sin(np.outer(tt, w))).round(4)
            poses[0] = 0.0
            kfs.append({"motion": "samples", "rate_hz": hz, "poses": poses.tolist()})
            t += tt[-1]
        else:
            kf: dict = {"pose": pose()}
            if rng.uniform() < 0.3:
                kf["interpolation"] = "ptp"
            if rng.uniform() < 0.15:
                kf["hold"] = round(float(rng.uniform(0, 2)), 3)
            if rng.uniform() < 0.15:
                kf["stop"] = True
            if timed and rng.uniform() < 0.6:
                t += float(rng.uniform(0.3, 6.0))
                kf["t"] = round(t, 3)
            kfs.append(kf)
    if len(kfs) == 1:
        kfs[0]["hold"] = 1.0
    doc["keyframes"] = kfs
    return doc


def random_rig(seed: int) -> dict:
    """A rig document, deterministic in `seed`: the paper rig's ceiling triangle (and height),
    platform and floor triangles scaled by 0.8–1.25, about half its anchors moved by a few
    centimetres each, mass 60–160 kg with a CG up to ~5 cm off, its inertia in proportion, and
    limits anywhere in a plausible range. Not every one passes the rig's own checks at home."""
    import copy
    from importlib import resources

    import yaml

    base = yaml.safe_load(resources.files("planner.rigs").joinpath("williams2007.yaml").read_text())
    rng = np.random.default_rng(seed)
    doc = copy.deepcopy(base)
    doc["name"] = f"random-rig-{seed}"
    s_top, s_plat, s_floor = rng.uniform(0.8, 1.25, 3)
    for i, c in enumerate(doc["cables"]):
        a, b = np.array(c["anchor_m"]), np.array(c["attachment_m"])
        if i < 6:
            a[:2] *= s_top
            a[2] *= rng.uniform(0.9, 1.15) if i % 2 == 0 else 1.0
            b[:2] *= s_plat
        else:
            a[:2] *= s_floor
        a += rng.normal(0, 0.03, 3) * (rng.random() < 0.5)
        c["anchor_m"], c["attachment_m"] = [float(x) for x in a], [float(x) for x in b]
    doc["mass_kg"] = float(base["mass_kg"] * rng.uniform(0.6, 1.6))
    doc["cg_m"] = [float(x) for x in rng.normal(0, 0.05, 3)]
    k = doc["mass_kg"] / base["mass_kg"]
    doc["inertia_kg_m2"] = [[float(v * k * rng.uniform(0.8, 1.2)) if i == j else 0.0 for j, v in enumerate(row)]
                            for i, row in enumerate(base["inertia_kg_m2"])]
    lim = doc["limits"]
    lim["cable_speed_max_m_s"] = float(rng.uniform(0.8, 3.0))
    lim["cable_accel_max_m_s2"] = float(rng.uniform(3.0, 15.0))
    lim["cable_jerk_max_m_s3"] = float(rng.uniform(20.0, 120.0))
    lim["tension_min_N"] = float(rng.uniform(5.0, 80.0))
    lim["tension_max_N"] = float(rng.uniform(1500.0, 4000.0))
    doc["home_pose"] = [0.0, 0.0, float(rng.uniform(1.3, 1.7)), 0.0, 0.0, 0.0]
    return doc


@functools.cache
def load_random_rig(seed: int):
    """`random_rig(seed)` as a loaded, checked `Rig` (raises the rig's InputError where it fails
    its own checks at home)."""
    from planner.rigs.loading import rig_from_document

    return rig_from_document(random_rig(seed))
