"""The sampled track: what hardware plays and verification checks. A frozen value of arrays.

Shapes (K samples, n cables): t (K,) [s]; p, v, a (K, 3) position, velocity, acceleration of P
in {B}; q (K, 4) orientation quaternion [x, y, z, w]; omega, alpha (K, 3) angular velocity and
acceleration in {B}; lengths, speeds, accels, jerks (K, n) per cable [m, m/s, m/s², m/s³];
tensions (K, n) [N]. jerks are finite differences of the sampled accelerations.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True, eq=False)
class Track:
    rate_hz: float
    t: np.ndarray
    p: np.ndarray
    q: np.ndarray
    v: np.ndarray
    omega: np.ndarray
    a: np.ndarray
    alpha: np.ndarray
    lengths: np.ndarray
    speeds: np.ndarray
    accels: np.ndarray
    jerks: np.ndarray
    tensions: np.ndarray
    segment: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=int))

    @property
    def n_samples(self) -> int:
        return int(self.t.size)

    @property
    def duration(self) -> float:
        return float(self.t[-1]) if self.t.size else 0.0

    def replace(self, **changes) -> Track:
        from dataclasses import replace

        return replace(self, **changes)

    def at_index(self, k: int) -> dict:
        return {name: getattr(self, name)[k].tolist() for name in ("p", "q", "v", "omega", "lengths", "tensions")}
