"""Planned and PTP moves' ladders (planner/pipeline/moves.py) and the shortest jerk phase of a
move planned again (planner/trajectory/scaling.py `jerk_for_phases`)."""

import numpy as np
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
