"""Safe stops (planner.verification.safestop), checked against an independent replay of a stop."""

from dataclasses import dataclass, replace

import numpy as np
import pytest

from planner.pipeline.sampling import distribute_tensions, sample_segments
from planner.verification.rigid_body import RigArrays
from planner.verification.safestop import STOP_TIMES_S, safe_stops_from_track, warp_states
from planner.verification.verify import verify_track


def _arrays(rig) -> RigArrays:
    """The verifier's view of a rig: its document as arrays."""
    return RigArrays.from_document(rig.to_json_dict())


def test_warp_profile_is_a_jerk_limited_stop():
    T = np.array([[0.8]])
    f = np.linspace(0, 1, 20001)[None, :]
    d, v, a, j = warp_states(T, f)
    tau = (T * f)[0]
    assert v[0, 0] == pytest.approx(1.0) and v[0, -1] == pytest.approx(0.0, abs=1e-9) and a[0, -1] == pytest.approx(0.0, abs=1e-9)
    assert d[0, -1] == pytest.approx(0.4)  # T/2 of nominal time
    np.testing.assert_allclose(np.gradient(d[0], tau), v[0], atol=1e-3)
    np.testing.assert_allclose(np.gradient(v[0], tau), a[0], atol=2e-2)
    assert np.all(np.diff(v[0]) <= 1e-12)


@dataclass(frozen=True)
class _Warped:
    """The nominal timing slowed by the stop's warp from nominal time t0 (a timing value)."""

    base: object
    t0: float
    T: float

    @property
    def duration(self):
        return self.T + 0.2  # then at rest

    def at_time(self, t):
        t = np.asarray(t, dtype=float)
        d, v, a, _ = (x[0] for x in warp_states(np.array([[self.T]]), np.clip(t / self.T, 0, 1)[None, :]))
        v = np.where(t >= self.T, 0.0, v)
        a = np.where(t >= self.T, 0.0, a)
        s, sd, sdd = self.base.at_time(self.t0 + d)
        return s, sd * v, sdd * v**2 + sd * a


@pytest.mark.parametrize("name", ["car_chicane", "roller_coaster_crest"])
def test_the_certified_stop_replays_within_every_limit(compiled_rides, name):
    c = compiled_rides[name]
    stops = safe_stops_from_track(_arrays(c.rig), c.limits.to_dict(), c.track)
    assert stops.ok.all() and stops.time_s.max() <= max(STOP_TIMES_S)
    move = next(s for s in c.segments if s.kind == "move" and not s.authored)
    sel = np.flatnonzero(c.track.segment == move.index)
    k = int(sel[np.argmax(np.abs(c.track.speeds[sel]).max(axis=1))])  # the fastest sample of the move
    T = float(stops.time_s[k])
    assert 0 < T < np.inf
    seg = replace(move, timing=_Warped(move.timing, float(c.track.t[k] - move.start), T), start=0.0, index=0)
    track = sample_segments(c.rig, [seg], c.track.rate_hz)
    track = distribute_tensions(c.rig, c.limits, track, [seg], margin=0.0, t_ref=0.5 * (c.limits.tension_min_N + c.limits.tension_max_N))
    rep = verify_track(track, c.rig.to_json_dict(), c.limits.to_dict())
    # it starts moving, so only its end is at rest (and its own stops are not the subject)
    failed = [x["message"] for x in rep["checks"] if not x["ok"] and x["name"] not in ("rest_at_ends", "safe_stop")]
    assert not failed
    assert np.abs(track.v[-1]).max() == 0.0 and np.abs(track.v[0]).max() > 0.5
    # the stop is where the certificate says: T long, and the platform travelled that far
    travel = np.sum(np.linalg.norm(np.diff(track.p, axis=0), axis=1))
    assert travel == pytest.approx(stops.distance_m[k], rel=0.02, abs=1e-3)


def test_without_a_feasible_stop_verification_fails_and_names_the_time(compiled_rides):
    c = compiled_rides["car_chicane"]
    lim = c.limits.to_dict()
    # a jerk limit the nominal just meets: hard stops add jerk, and at the fastest samples even
    # the gentlest stop in STOP_TIMES_S cannot stay under it
    lim["cable_jerk_max_m_s3"] = float(np.abs(np.gradient(np.gradient(c.track.speeds, 1e-3, axis=0), 1e-3, axis=0)).max()) * 0.999
    stops = safe_stops_from_track(_arrays(c.rig), lim, c.track)
    assert not stops.ok.all()
    rep = verify_track(c.track, c.rig.to_json_dict(), lim)
    chk = next(x for x in rep["checks"] if x["name"] == "safe_stop")
    assert not chk["ok"] and chk["worst"] == (~stops.ok).sum() and chk["time_s"] is not None
    assert rep["safe_stop"]["failed_samples"] == chk["worst"]


def _stop_passes_plainly(track, wrenches, limits, k: int, T: float) -> tuple[bool, float]:
    """The stop of the module docstring for sample k and stop length T, written out per window
    and cable, without tables, screens or ranges; its wrench checked with the planner's exact
    feasibility (`physics.feasibility`, itself tested against linprog), not the verifier's.
    `wrenches`: S (K, 6, n), the static, nominal and velocity wrenches w_s, w_n, W_v (K, 6).
    Returns (passes, nominal sample index where the stop ends)."""
    from planner.physics.feasibility import tension_margins_from_wrenches
    from planner.verification.safestop import stop_instants

    rate = float(track.rate_hz)
    sp = np.asarray(track.speeds)
    acc = np.gradient(sp, 1 / rate, axis=0)
    jrk = np.gradient(acc, 1 / rate, axis=0)
    K = sp.shape[0]
    x1, x2, x3 = (np.abs(np.concatenate([x, x[-1:]])) for x in (sp, acc, jrk))
    d, sv, sa, sj = warp_states(T, stop_instants(T))
    j = np.maximum.accumulate(np.clip(np.floor(k + d * rate + 1e-9).astype(int), 0, K - 1))
    at_rest = np.flatnonzero(np.abs(sp[k:]).max(axis=1) <= 1e-6)
    j = np.minimum(j, k + at_rest[0] if at_rest.size else K - 1)  # a stop ends at the next rest
    V, A, J = limits["cable_speed_max_m_s"], limits["cable_accel_max_m_s2"], limits["cable_jerk_max_m_s3"]
    for m in range(d.size - 1):
        w = slice(j[m], j[m + 1] + 2)
        W1, W2, W3 = x1[w].max(axis=0), x2[w].max(axis=0), x3[w].max(axis=0)
        v, a_, j_ = sv[m], max(abs(sa[m]), abs(sa[m + 1])), max(abs(sj[m]), abs(sj[m + 1]))
        if np.any(W1 * v > V) or np.any(W2 * v**2 + W1 * a_ > A) or np.any(W3 * v**3 + 3 * W2 * v * a_ + W1 * j_ > J):
            return False, -1
    S, w_s, w_n, W_v = wrenches
    w = (1 - sv[:, None] ** 2) * w_s[j] + sv[:, None] ** 2 * w_n[j] + sa[:, None] * W_v[j]
    if np.any(tension_margins_from_wrenches(S[j], w, limits["tension_min_N"], limits["tension_max_N"]) < -1e-9):
        return False, -1
    return True, int(j[-1])


@pytest.mark.parametrize("tight", [None, "jerk", "tension"])
def test_safe_stops_are_the_shortest_plain_certificate_in_any_split(compiled_rides, tight):
    """Against the certificate written out plainly: each checked sample gets the shortest stop
    that passes, from its own speeds and tensions; and the result does not depend on how the
    track is split into ranges. `tight` narrows a limit until many samples fail the screen with
    the cables' maxima: the jerk limit (half of the moving samples get no stop) or the tension
    range (shrunk until the tightest moving sample keeps 2 N of margin: stops fail or get
    longer, since the wrench of slowing down along the velocity needs margin)."""
    from planner.physics.kinematics import structure_matrices_from_transforms
    from planner.physics.statics import required_wrenches
    from planner.physics.transforms import rotations_from_quaternions, transforms_from_rotations
    from planner.verification.safestop import SafeStopPlan

    c = compiled_rides["car_chicane"]
    lim = c.limits.to_dict()
    tr = c.track
    nominal = safe_stops_from_track(_arrays(c.rig), lim, tr)
    if tight == "jerk":  # as in the test above: the fastest samples have no stop, the others long ones
        lim["cable_jerk_max_m_s3"] = float(np.abs(np.gradient(np.gradient(tr.speeds, 1e-3, axis=0), 1e-3, axis=0)).max()) * 0.999
    if tight == "tension":  # the box shrunk until the least exact margin of a moving sample's wrench is 2 N
        from planner.physics.feasibility import tension_margins_from_wrenches
        from planner.physics.statics import wrenches_of_samples

        moving = np.abs(tr.speeds).max(axis=1) > 1e-6
        S_n, w_n = wrenches_of_samples(c.rig, tr, moving)
        delta = float(tension_margins_from_wrenches(S_n, w_n, lim["tension_min_N"], lim["tension_max_N"]).min()) - 2.0
        lim |= {"tension_min_N": lim["tension_min_N"] + delta, "tension_max_N": lim["tension_max_N"] - delta}
    plan = SafeStopPlan.from_track(_arrays(c.rig), lim, tr)
    whole = plan.join(plan.parts(1), [plan.solve(p) for p in plan.parts(1)])
    for n in (2, 3, 7):
        parts = plan.parts(n)
        assert len(parts) == n and parts[0][0] == 0 and parts[-1][1] == tr.t.size
        split = plan.join(parts, [plan.solve(p) for p in parts])
        for a, b in (("time_s", "time_s"), ("distance_m", "distance_m"), ("ok", "ok")):
            np.testing.assert_array_equal(getattr(split, a), getattr(whole, b))
    fixed = plan.fixed_parts(1000)
    assert fixed[0][0] == 0 and fixed[-1][1] == tr.t.size and all(b - a == 1000 for a, b in fixed[:-1])
    whole_fixed = plan.join(fixed, [plan.solve(p) for p in fixed])
    np.testing.assert_array_equal(whole_fixed.distance_m, whole.distance_m)
    # each range from a plan of just its window (the verification's blocks of stops): the same
    K, halo = tr.t.size, plan.reach + 5
    windowed = [SafeStopPlan.from_track(_arrays(c.rig), lim, tr, window=(max(0, a - halo), min(K, b + halo))).solve((a, b)) for a, b in fixed]
    for a in ("time_s", "distance_m", "ok"):
        np.testing.assert_array_equal(np.concatenate([getattr(r, a) for r in windowed]), getattr(whole, a))
    assert whole.ok.all() == (tight is None)  # a tight limit leaves some samples without a stop
    assert len(np.unique(whole.time_s)) > 8  # short and long stops
    # the oracle's wrenches: the planner's statics, from the samples
    Tm = transforms_from_rotations(rotations_from_quaternions(tr.q), tr.p)
    wrenches = (structure_matrices_from_transforms(c.rig, Tm), required_wrenches(c.rig, Tm),
                required_wrenches(c.rig, Tm, omega=tr.omega, acc=tr.a, alpha=tr.alpha),
                required_wrenches(c.rig, Tm, acc=tr.v, alpha=tr.omega, gravity=False))
    moving = np.flatnonzero(np.abs(tr.speeds).max(axis=1) > 1e-6)
    rng = np.random.default_rng(3)
    picks = set(rng.choice(moving, 60, replace=False)) | {int(np.argmax(np.where(np.isfinite(whole.time_s), whole.time_s, 0)))}
    assert set(np.flatnonzero(whole.time_s == 0)).isdisjoint(moving)  # samples at rest need no stop
    if tight:  # and samples where the tight limit decides: some without a stop, some whose stop
        # it lengthened, and the samples around each edge between those with and without a stop
        # (where the certificate is tight)
        edges = np.flatnonzero(np.diff(whole.ok.astype(int)))
        picks |= set(rng.choice(np.flatnonzero(~whole.ok), 10)) | set(rng.choice(np.flatnonzero(whole.ok & (whole.time_s != nominal.time_s)), 10))
        picks |= {k for e in edges for k in range(e - 3, e + 5)} & set(moving.tolist())
    arc = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(tr.p, axis=0), axis=1))])
    for k in sorted(picks):
        for T in STOP_TIMES_S:
            passes, end = _stop_passes_plainly(tr, wrenches, lim, int(k), T)
            if passes:
                assert whole.time_s[k] == T and whole.ok[k], (k, T, whole.time_s[k])
                assert whole.distance_m[k] == pytest.approx(arc[end] - arc[k], abs=1e-12)
                break
        else:
            assert not whole.ok[k] and np.isinf(whole.time_s[k])


def test_a_stop_is_certified_when_redistributing_the_tensions_holds_it(compiled_rides):
    """Exact in its tensions: with the lower tension bound raised above some of the track's own
    tensions (every wrench still feasible in the narrower box), a certificate that keeps the
    track's fixed combination t_s + σ̇² (t_n − t_s) + σ̈ S⁺W_v fails at once (σ̇ = 1 gives t_n,
    below the bound), while the stop's wrench lies in the zonotope: a controller that
    redistributes the tensions every cycle can stop there."""
    from planner.physics.feasibility import tension_margins_from_wrenches
    from planner.physics.statics import wrenches_of_samples

    c = compiled_rides["car_chicane"]
    tr = c.track
    lim = c.limits.to_dict()
    moving = np.abs(tr.speeds).max(axis=1) > 1e-6
    lim["tension_min_N"] = float(np.quantile(tr.tensions[moving].min(axis=1), 0.05))  # above the least tension of 5 % of the samples
    below = moving & (tr.tensions.min(axis=1) < lim["tension_min_N"])
    S, w = wrenches_of_samples(c.rig, tr, below)
    assert below.sum() > 10 and tension_margins_from_wrenches(S, w, lim["tension_min_N"], lim["tension_max_N"]).min() > 20.0
    stops = safe_stops_from_track(_arrays(c.rig), lim, tr)
    assert stops.ok[below].all() and np.isfinite(stops.time_s[below]).all()


def test_path_lengths_are_the_summed_steps_with_the_same_bits_from_any_start():
    """The stop distances: sums of the steps between two samples (an oracle: math.fsum), and
    the same bits when asked with more samples before (another range of stops)."""
    import math

    from planner.verification.safestop import ARC_ANCHOR, path_lengths

    rng = np.random.default_rng(3)
    p = np.cumsum(rng.normal(size=(5 * ARC_ANCHOR + 77, 3)) * 1e-3, axis=0)
    k = rng.integers(0, p.shape[0] - 1, size=400)
    j = np.minimum(k + rng.integers(0, 3 * ARC_ANCHOR, size=k.size), p.shape[0] - 1)
    d = path_lengths(p, k, j)
    steps = np.linalg.norm(np.diff(p, axis=0), axis=1)
    exact = np.array([math.fsum(steps[a:b]) for a, b in zip(k, j)])
    np.testing.assert_allclose(d, exact, rtol=1e-12, atol=1e-15)
    sub = k > 2 * ARC_ANCHOR + 5
    np.testing.assert_array_equal(path_lengths(p, k[sub], j[sub]), d[sub])  # without the early samples
    np.testing.assert_array_equal(path_lengths(p, k[:1], k[:1]), [0.0])
    for a, b in ((0, ARC_ANCHOR), (ARC_ANCHOR, 2 * ARC_ANCHOR), (5, 3 * ARC_ANCHOR), (ARC_ANCHOR, ARC_ANCHOR)):  # ends on anchors
        got = path_lengths(p, np.array([a]), np.array([b]))
        np.testing.assert_allclose(got, [math.fsum(steps[a:b])], rtol=1e-12, atol=1e-15)


def test_window_maxima_from_the_sparse_table_are_the_windows_maxima():
    from planner.verification.safestop import range_max_at, sparse_table, window_rows

    rng = np.random.default_rng(21)
    x = rng.normal(size=(700, 3))
    longest = 90
    flat = sparse_table(x, longest).reshape(-1, 3)
    lo = rng.integers(0, 700 - longest, size=(400, 7))
    hi = lo + rng.integers(0, longest, size=lo.shape)
    ia, ib = window_rows(lo, hi, x.shape[0])
    got = range_max_at(flat, ia, ib)
    want = np.array([[x[a : b + 1].max(axis=0) for a, b in zip(ra, rb)] for ra, rb in zip(lo, hi)])
    np.testing.assert_array_equal(got, want)
    lev = np.floor(np.log2(hi - lo + 1)).astype(np.intp)  # the levels as first computed
    np.testing.assert_array_equal(ia, lev * x.shape[0] + lo)
