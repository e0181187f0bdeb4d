"""Time scalings (planner/trajectory/scaling.py): the rest-to-rest profile along a path."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from planner.trajectory.scaling import SmoothTimeScaling


@settings(max_examples=60, deadline=None)
@given(s_end=st.floats(1e-7, 5.0), v=st.floats(0.01, 2.0), a=st.floats(0.05, 20.0), j=st.floats(0.5, 2000.0))
def test_a_rest_to_rest_profile_meets_its_limits_and_ends_at_rest(s_end, v, a, j):
    sc = SmoothTimeScaling.rest_to_rest(s_end, v, a, j)
    t = np.linspace(0.0, sc.duration, 3001)
    s, sd, sdd = sc.at_time(t)
    jerk = sc.jerk_at(t)
    assert s[0] == 0.0 and abs(s[-1] - s_end) <= 1e-12 * s_end and sd[0] == 0.0 and sdd[0] == 0.0
    assert abs(sd[-1]) <= 1e-12 * v and abs(sdd[-1]) <= 1e-12 * a  # (the last piece evaluated at its end: rounding)
    assert np.all(np.diff(s) >= -1e-12 * s_end)
    # (the jerk of a short piece is a difference of its quintic's coefficients over h³ … h⁵: measured up to 3e-4 of
    # rounding on jerk phases of 3e-5 s, 0.5 m along; the planner's checks leave its jerk fraction, 3 % and more)
    assert sd.max() <= v * (1 + 1e-9) and np.abs(sdd).max() <= a * (1 + 1e-9) and np.abs(jerk).max() <= j * (1 + 1e-3)


def _textbook_duration(s_end: float, v: float, a: float, j: float) -> float:
    """The fastest rest-to-rest duration in closed form (an oracle independent of Ruckig): jerk
    phases of tj = a/j around a constant acceleration tc, and a cruise at v where the distance
    allows it."""
    tj = a / j
    if a * tj > v:  # the jerk phases alone reach v: a is never reached
        tj = np.sqrt(v / j)
    vp = j * tj**2 if a * (a / j) > v else None
    if vp is not None:  # (v reached through jerk phases only)
        d_acc = vp * 2 * tj
        return 4 * tj + (s_end - d_acc) / v if s_end >= d_acc else 4 * (s_end / (2 * j)) ** (1 / 3)
    if s_end <= 2 * a * tj**2:  # jerk phases only, a not reached
        return 4 * (s_end / (2 * j)) ** (1 / 3)
    tc = (-3 * tj + np.sqrt(tj**2 + 4 * s_end / a)) / 2  # s = a (tj + tc)(2 tj + tc)
    if a * (tj + tc) <= v:  # a reached, v not
        return 4 * tj + 2 * tc
    tc = v / a - tj  # a and v reached: cruise for the rest
    return 2 * (2 * tj + tc) + (s_end - v * (2 * tj + tc)) / v


@pytest.mark.parametrize("s_end, v, a, j", [(2.0, 0.5, 2.0, 20.0), (1e-3, 0.5, 4.0, 50.0), (0.3, 1.0, 0.5, 100.0), (0.05, 2.0, 4.0, 50.0),
                                            (1.0, 0.1, 4.0, 5.0)])
def test_a_rest_to_rest_profile_is_the_textbook_one(s_end, v, a, j):
    assert SmoothTimeScaling.rest_to_rest(s_end, v, a, j).duration == pytest.approx(_textbook_duration(s_end, v, a, j), rel=1e-9)
