"""The washout's filters against their transfer functions (scipy.signal as the oracle) and the
tilt channel's rate limit."""

import numpy as np
import pytest
from scipy import signal

from planner.cueing.filters import TransferFunction, highpass_angle, highpass_position, lowpass2, rate_limited
from planner.cueing.telemetry import Telemetry
from planner.cueing.washout import WashoutParams, washout

DT = 0.01


def _input(rng, n=3000):
    """A rich input: steps, ramps and band-limited noise."""
    t = np.arange(n) * DT
    u = 3.0 * (t > 2) - 5.0 * (t > 9) + 2.0 * np.clip(t - 15, 0, 3) + np.convolve(rng.standard_normal(n), np.ones(20) / 20, "same")
    return t, u


@pytest.mark.parametrize("tf", [highpass_position(2.5, 1.0, 1.0), highpass_position(1.2, 0.7, 0.3), highpass_angle(1.0, 1.0),
                                highpass_angle(2.0, 0.5), lowpass2(3.0), lowpass2(2 * np.pi * 3, 0.7),
                                TransferFunction((2.0, 1.0, 0.5), (1.0, 3.0, 2.0))],  # biproper
                         ids=["hp-pos", "hp-pos-2", "hp-ang", "hp-ang-2", "lp", "lp-2", "biproper"])
def test_filters_match_their_transfer_function(tf):
    t, u = _input(np.random.default_rng(7))
    _, want, _ = signal.lsim(signal.lti(tf.num, tf.den), u, t)  # linear interpolation between samples, from rest
    got = tf.response(u, DT)
    assert np.max(np.abs(got - want)) <= 1e-8 * (1 + np.max(np.abs(want)))
    # and the frequency response is the transfer function's
    w = np.array([0.1, 1.0, 5.0])
    _, h = signal.freqs(tf.num, tf.den, w)
    np.testing.assert_allclose(tf.at(1j * w), h, rtol=1e-12)


def test_batched_columns_are_independent_filters():
    rng = np.random.default_rng(3)
    u = rng.standard_normal((500, 3))
    tf = highpass_position(2.5, 1.0, 1.0)
    both = tf.response(u, DT)
    for j in range(3):
        np.testing.assert_allclose(both[:, j], tf.response(u[:, j], DT), atol=1e-14)


def test_washout_positions_return_to_neutral_under_a_sustained_acceleration():
    tf = highpass_position(2.5, 1.0, 1.0)
    u = np.r_[np.zeros(100), np.full(3000, 4.0)]
    x = tf.response(u, DT)
    assert abs(x[-1]) < 1e-6 and np.abs(x).max() > 0.1  # moves with the onset, then washes out


def test_rate_limited_follows_within_its_rate():
    x = np.r_[np.zeros(50), np.ones(200), -np.ones(200)]
    y = rate_limited(x, DT, 2.0)
    assert np.abs(np.diff(y)).max() <= 2.0 * DT + 1e-15
    assert y[-1] == -1.0 and y[249] == 1.0  # reaches the target when it has time to


def _telemetry(fx, fy=None, rate=100.0):
    n = fx.size
    f = np.zeros((n, 3))
    f[:, 0], f[:, 2] = fx, 9.81
    if fy is not None:
        f[:, 1] = fy
    return Telemetry(t=np.arange(n) / rate, specific_force=f, angular_velocity=np.zeros((n, 3)))


@pytest.mark.parametrize("rate_deg_s", [3.0, 5.0])
def test_tilt_coordination_keeps_its_rate_limit_and_delivers_sustained_force(rate_deg_s):
    t = np.arange(3001) * DT
    fx = 3.0 * ((t > 3) & (t < 18)) - 2.0 * ((t > 18) & (t < 26))  # steps: the limiter is active
    p = WashoutParams(tilt_rate_max_deg_s=rate_deg_s, fade_s=1.0)
    ch = washout(_telemetry(fx, fy=-1.5 * (t > 5)), p)
    inner = (t > p.fade_s + 0.05) & (t < t[-1] - p.fade_s - 0.05)  # (the end fade scales the tilt itself)
    rate = np.abs(np.gradient(ch.tilt, DT, axis=0))[inner]
    assert rate.max() <= np.deg2rad(rate_deg_s) * (1 + 1e-6)
    assert rate[:, 1].max() >= 0.9 * np.deg2rad(rate_deg_s)  # and it is the limit that acts
    # sustained +3 m/s² (after 15 s): pitch nose up, gravity gives −g sin β = +3 (tilt gain 1)
    k = np.searchsorted(t, 17.5)
    assert -9.81 * np.sin(ch.tilt[k, 1]) == pytest.approx(3.0, rel=0.02)
    assert 9.81 * np.sin(ch.tilt[k, 0]) == pytest.approx(-1.5, rel=0.02)  # roll delivers f_y
    assert ch.tilt[:, 2].max() == 0.0  # no yaw from tilt
