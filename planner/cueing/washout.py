"""Classical washout (Reid & Nahon): vehicle telemetry → platform pose offsets about a neutral pose.

Three channels, on uniformly sampled telemetry (vehicle frame x forward, y left, z up = the
rider's axes = the platform's; `planner.cueing.telemetry`):

1. **Prefilter**: every input through `lowpass2(2π input_lp_hz)` (content the cables cannot
   follow within their jerk and the rider's onset limit is dropped rather than clipped).
2. **Translational (high-pass)**: per axis, the scaled specific-force deviation from rest
   a = k_f (f − (0, 0, g)) through `highpass_position(ω, ζ, ω_b)`: the platform position [m]
   that accelerates with the onset of a and returns to neutral under a sustained one.
3. **Tilt coordination (low-pass)**: the sustained, scaled longitudinal and lateral specific
   force through `lowpass2(ω_tilt, ζ_tilt)`, turned into the tilt that makes gravity deliver
   it, pitch β = −asin(f_x / g), roll γ = asin(f_y / g) (at most `tilt_max_deg`), followed
   at most at `tilt_rate_max_deg_s` (below the rider's rotation threshold: the tilt is felt as
   force, not as rotation), then smoothed by `lowpass2(tilt_smooth_rad_s)` (unit-gain, positive
   impulse response: it keeps the rate bound and removes the limiter's corners).
4. **Rotational (high-pass)**: the scaled angular velocity k_w ω through `highpass_angle(ω, ζ)`:
   the onsets of roll, pitch and yaw, washed out to zero angle; added to the tilt.

Then a C² fade (smoothstep over `fade_s`) at both ends, so the cue starts and ends at rest at
the neutral pose, at the vehicle's own times (nothing is stretched). What keeps the result in
the rig's workspace and limits is `planner.cueing.cue` (box scaling and the verified iteration).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .filters import highpass_angle, highpass_position, lowpass2, rate_limited
from .telemetry import GRAVITY_M_S2, Telemetry


def _v3(*x: float):
    return field(default=tuple(float(v) for v in x))


@dataclass(frozen=True)
class WashoutParams:
    """Washout parameters, per axis [x, y, z] (translation) or [roll x, pitch y, yaw z] (rotation)."""

    #: scale of the specific-force deviation fed to the translational channel [1]
    gain_f: tuple[float, float, float] = _v3(0.6, 0.6, 0.5)
    #: translational high-pass: natural frequency [rad/s], damping [1], third-order break [rad/s]
    hp_omega_rad_s: tuple[float, float, float] = _v3(2.5, 2.5, 4.0)
    hp_zeta: tuple[float, float, float] = _v3(1.0, 1.0, 1.0)
    hp_break_rad_s: tuple[float, float, float] = _v3(1.0, 1.0, 1.0)
    #: scale of the specific force fed to tilt coordination, x → pitch, y → roll [1]
    tilt_gain: tuple[float, float] = (1.0, 1.0)
    #: tilt low-pass natural frequency [rad/s] and damping [1]
    tilt_omega_rad_s: float = 5.0
    tilt_zeta: float = 1.0
    #: largest tilt [deg] (pitch, roll) and its rate limit [deg/s]
    tilt_max_deg: tuple[float, float] = (25.0, 20.0)
    tilt_rate_max_deg_s: float = 5.0
    #: the smoothing low-pass after the rate limit [rad/s]
    tilt_smooth_rad_s: float = 10.0
    #: scale of the angular velocity fed to the rotational channel [1]
    gain_w: tuple[float, float, float] = _v3(0.5, 0.5, 0.5)
    #: rotational high-pass natural frequency [rad/s] and damping [1]
    rot_omega_rad_s: tuple[float, float, float] = _v3(1.0, 1.0, 1.0)
    rot_zeta: tuple[float, float, float] = _v3(1.0, 1.0, 1.0)
    #: input prefilter corner [Hz] (second order, critically damped)
    input_lp_hz: float = 3.0
    #: fade-in and fade-out at the ends [s]
    fade_s: float = 1.0

    def to_dict(self) -> dict:
        from dataclasses import asdict

        return {k: list(v) if isinstance(v, tuple) else v for k, v in asdict(self).items()}


def smoothstep_fade(t: np.ndarray, duration: float, fade: float) -> np.ndarray:
    """C² fade weight: 0 → 1 over [0, fade], 1 → 0 over the last `fade` seconds (quintic smoothstep)."""

    def step(x):
        x = np.clip(x, 0.0, 1.0)
        return x**3 * (10 - 15 * x + 6 * x**2)

    f = min(fade, duration / 2)
    return step(t / f) * step((duration - t) / f) if f > 0 else np.ones_like(t)


@dataclass(frozen=True, eq=False)
class WashoutChannels:
    """The washout's result on the telemetry's uniform grid t (N,) [s]: translation (N, 3) [m] and
    the tilt and rotational angles (N, 3) [rad, roll x, pitch y, yaw z], the fade applied."""

    t: np.ndarray
    translation: np.ndarray
    tilt: np.ndarray
    rotation: np.ndarray

    @property
    def angles(self) -> np.ndarray:
        return self.tilt + self.rotation

    def offsets_deg(self, scale: float = 1.0) -> np.ndarray:
        """(N, 6) pose offsets [x, y, z, alpha (yaw), beta (pitch), gamma (roll)] [m, deg], scaled."""
        a = np.rad2deg(self.angles)
        return scale * np.concatenate([self.translation, a[:, 2:3], a[:, 1:2], a[:, 0:1]], axis=1)


def washout(tel: Telemetry, params: WashoutParams = WashoutParams()) -> WashoutChannels:
    """The classical washout of uniformly sampled telemetry (the module docstring)."""
    p = params
    t = tel.t
    dt = float(t[1] - t[0])
    pre = lowpass2(2 * np.pi * p.input_lp_hz, 1.0)
    f = pre.response(tel.specific_force - np.array([0.0, 0.0, GRAVITY_M_S2]), dt)
    w = pre.response(tel.angular_velocity, dt)
    fade = smoothstep_fade(t, float(t[-1]), p.fade_s)[:, None]
    f, w = f * fade, w * fade  # the filters start from rest at rest
    trans = np.stack([highpass_position(p.hp_omega_rad_s[j], p.hp_zeta[j], p.hp_break_rad_s[j]).response(p.gain_f[j] * f[:, j], dt)
                      for j in range(3)], axis=1)
    lp = lowpass2(p.tilt_omega_rad_s, p.tilt_zeta)
    smooth = lowpass2(p.tilt_smooth_rad_s, 1.0)
    tilt = np.zeros_like(trans)
    rate = np.deg2rad(p.tilt_rate_max_deg_s)
    for j, (axis, sign) in enumerate(((1, -1.0), (0, 1.0))):  # f_x → pitch (y axis), f_y → roll (x axis)
        lim = np.sin(np.deg2rad(p.tilt_max_deg[j]))
        target = sign * np.arcsin(np.clip(p.tilt_gain[j] * lp.response(f[:, j], dt) / GRAVITY_M_S2, -lim, lim))
        tilt[:, axis] = smooth.response(rate_limited(target, dt, rate), dt)
    rot = np.stack([highpass_angle(p.rot_omega_rad_s[j], p.rot_zeta[j]).response(p.gain_w[j] * w[:, j], dt) for j in range(3)], axis=1)
    return WashoutChannels(t=t, translation=trans * fade, tilt=tilt * fade, rotation=rot * fade)
