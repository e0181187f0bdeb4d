"""Planned and PTP moves' ladders (planner/pipeline/moves.py) and the shortest jerk phase of a
move planned again (planner/trajectory/scaling.py `jerk_for_phases`)."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from planner.pipeline.context import Place, Violation
from planner.pipeline.moves import MIN_PHASE_S, RETRY_FRACTIONS, _untimed, min_phase_s, replan_rung
from planner.trajectory.canonical import TimingFailed
from planner.trajectory.scaling import SmoothTimeScaling, jerk_for_phases


def test_the_replan_ladders_step_and_end_where_they_say():
    assert [replan_rung("ptp", r) for r in (0, 1, 2, 4, 6, 7, 8)] == [2, 3, 4, 6, 8, 8, None]
    last = len(RETRY_FRACTIONS) - 1
    assert [replan_rung("move", r) for r in (0, 3, 7, last - 1, last)] == [3, 4, 8, last, None]
    assert [min_phase_s("ptp", r) for r in (0, 1, 2, 4, 6, 8)] == [0.0, 0.0, MIN_PHASE_S, 2 * MIN_PHASE_S, 4 * MIN_PHASE_S, 8 * MIN_PHASE_S]
    assert [min_phase_s("move", r) for r in (0, 2, 3, 4, 5)] == [0.0, 0.0, MIN_PHASE_S, 2 * MIN_PHASE_S, 4 * MIN_PHASE_S]


@settings(max_examples=80, deadline=None)
@given(s_end=st.floats(1e-6, 3.0), v=st.floats(0.01, 2.0), a=st.floats(0.05, 20.0), j=st.floats(0.5, 2000.0),
       phase=st.floats(0.005, 0.3))
def test_the_jerk_for_phases_keeps_every_jerk_phase_at_least_that_long(s_end, v, a, j, phase):
    jj = jerk_for_phases(j, a, v, s_end, phase)
    assert 0 < jj <= j
    sc = SmoothTimeScaling.rest_to_rest(s_end, v, a, jj)
    h = np.diff(sc.t)
    jerk = sc.jerk_at(sc.t[:-1] + 0.5 * h)
    assert h[np.abs(jerk) > 1e-3 * jj].min() >= phase * (1 - 1e-6)  # (a short constant piece evaluates to ~1e-9 of the jerk)
    assert jerk_for_phases(j, a, v, s_end, 0.0) == j and jerk_for_phases(j, a, v, 0.0, phase) == j


def test_a_move_nothing_times_names_why():
    place = Place(4, (3, 5), 12.5)
    err = _untimed(place, TimingFailed("the LPs stalled"), {"limit_fraction": 0.2, "why": "no profile along the path either (none)"}, [])
    assert str(err).startswith("segment 4 (keyframes 3–5) could not be timed: the LPs stalled; no profile along the path")
    assert err.report["kind"] == "timing failed" and err.report["segment"] == 4 and err.report["keyframe"] == 3
    v = Violation("tension margin", None, 1.5, 5.0, 13.1)
    err = _untimed(place, TimingFailed("the LPs stalled"), {"limit_fraction": 0.2}, [v])
    assert "still breaks tension margin (1.500 vs limit 5.0 at t = 13.100 s) at 20.00% of the limits" in str(err)
    assert err.report["constraint"] == "tension margin" and err.report["value"] == 1.5 and err.report["time_s"] == 13.1


class _Timing:
    def __init__(self, duration):
        self.duration = duration


def _refine(monkeypatch, passes, duration, failed=(0.97, 1.0), passed=(0.97, 0.9)):
    """`moves._refined` on a synthetic move: a timing at (f_va, f_j) lasts `duration(f_va, f_j)`
    and passes its checks where `passes(f_va, f_j)`; returns (duration, stats, the fractions tried)."""
    from planner.pipeline import moves

    tried = []

    def timed(f_va, f_j, rung):
        tried.append((f_va, f_j))
        if f_j < 0:
            raise TimingFailed("never")
        return _Timing(duration(f_va, f_j)), {"jerk_fraction": f_j, "rung": rung}

    monkeypatch.setattr(moves, "_violations", lambda ctx, path, ts, place: [] if passes(*tried[-1]) else ["stop"])
    ts, stats = moves._refined(None, None, None, timed, failed, passed, 1, _Timing(duration(*passed)), {"jerk_fraction": passed[1]})
    return ts.duration, stats, tried


def test_a_move_passing_at_a_later_rung_is_refined_toward_the_rung_that_failed(monkeypatch):
    from planner.pipeline.moves import REFINE_STEPS

    d, stats, tried = _refine(monkeypatch, lambda va, j: j <= 0.98, lambda va, j: 2.0 - j)
    assert [j for _, j in tried] == pytest.approx([0.95, 0.975, 0.9875, 0.98125][:REFINE_STEPS])  # bisected between 1.0 (failed) and 0.9 (passed)
    best = max(j for _, j in tried if j <= 0.98)
    assert stats["jerk_fraction"] == best and d == 2.0 - best > 2.0 - 0.98 - 0.1 / 2**REFINE_STEPS and stats["refine_tries"] == REFINE_STEPS
    # a passing trial slower than the rung's own timing does not win (the SLP's results are local)
    d, stats, _ = _refine(monkeypatch, lambda va, j: True, lambda va, j: 1.0 if j == 0.9 else 0.5 + j)
    assert d == 1.0 and stats["jerk_fraction"] == 0.9
    # nothing between passes, or nothing is timed: the rung's own timing
    assert _refine(monkeypatch, lambda va, j: j <= 0.9, lambda va, j: 2.0 - j)[0] == 2.0 - 0.9
    assert _refine(monkeypatch, lambda va, j: True, lambda va, j: 2.0 - j, failed=(0.97, -1.0), passed=(0.97, -0.5))[0] == 2.5


def test_a_looser_acceleration_limit_no_longer_lengthens_a_move_that_fails_a_stop():
    """The loosening hunt's ride (any_ride 132 on the paper rig, at 100 Hz): at a cable
    acceleration limit of 8 m/s² its first move failed a safe stop at full jerk and passed at
    90 % of it in 0.975 s, where at 5.33 m/s² it passed at full jerk in 0.9613 s. Refined toward
    full jerk, the looser limit's move is the shorter."""
    from planner.model.ride import ride_from_document
    from planner.pipeline import compile_ride

    doc = {"format": "vss-ride/1", "name": "random-any-132", "rig": "williams2007", "output_rate_hz": 100.0,
           "keyframes": [{"pose": [0.3894, 0.3738, 1.2257, 11.6825, 2.3061, -7.0934]},
                         {"pose": [-0.3953, 0.2071, 1.5751, -6.5475, 7.274, 6.9115]},
                         {"pose": [-0.264, 0.342, 1.7519, -1.4323, -2.2788, -0.6256], "interpolation": "ptp"},
                         {"pose": [-0.0016, 0.0005, 1.6374, -4.3287, 5.9351, 10.5193], "hold": 1.204}]}
    loose, tight = (compile_ride(ride_from_document(doc | {"limits": {"cable_accel_max_m_s2": a}}), threads=1).segments[0]
                    for a in (8.0, 8.0 / 1.5))
    assert loose.stats["rung"] == 1 and loose.stats["refine_tries"] > 0 and tight.stats["rung"] == 0
    assert loose.duration <= tight.duration < 0.975
