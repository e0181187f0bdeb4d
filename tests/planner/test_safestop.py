"""Safe stops (planner.safestop), checked against an independent replay of a stop."""

from dataclasses import dataclass, replace

import numpy as np
import pytest

from planner.pipeline import distribute_tensions, sample_segments
from planner.safestop import STOP_TIMES_S, safe_stops_from_track, warp_states
from planner.verify import verify_track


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
    stops = safe_stops_from_track(c.rig, c.limits.to_dict(), c.track)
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
    stops = safe_stops_from_track(c.rig, lim, c.track)
    assert not stops.ok.all()
    rep = verify_track(c.track, c.rig.to_json_dict(), lim)
    chk = next(x for x in rep["checks"] if x["name"] == "safe_stop")
    assert not chk["ok"] and chk["worst"] == (~stops.ok).sum() and chk["time_s"] is not None
    assert rep["safe_stop"]["failed_samples"] == chk["worst"]
