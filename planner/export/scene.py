"""What a track file shows in Foxglove's 3D panel (and RViz2): markers, static frames, rider G.

* `/vss/markers` (MarkerArray, 30 Hz): the cables as one LINE_LIST in `vss_base`, each cable
  coloured by its tension on `TENSION_COLORMAP` from t_min to t_max; the platform outline and
  the cockpit box frame-locked in `vss_platform`, so they follow the 100 Hz `/tf` between
  marker messages.
* `/vss/scene` (MarkerArray, one message at the first sample, latched): what never moves, in
  `vss_base`: the anchors (spheres and their labels B1, B2, ...), the floor (a thin slab) and
  the ceiling (an outline) at the heights the interference checks use.
* `/tf_static` (one message): `vss_platform` → `vss_rider`, the rider point of the rig's safety
  settings (the frame of `/vss/rider`).
* `/vss/rider` (Vector3Stamped, every sample): the rider's G in `vss_rider` [g], the quantity
  the verification's rider envelope bounds (`planner.verification.safety.rider_g_from_samples`).
"""

from __future__ import annotations

import numpy as np

from ..model.rig import Rig
from ..model.track import Track
from .ros_msgs import CUBE, LINE_LIST, LINE_STRIP, SPHERE_LIST, TEXT_VIEW_FACING, MarkerSpec

BASE_FRAME = "vss_base"
PLATFORM_FRAME = "vss_platform"
RIDER_FRAME = "vss_rider"

#: Tension colour map: viridis at five stops, linear in between, from t_min (stop 0) to t_max
#: (stop 1), clipped outside: dark purple = slack side, yellow = the upper limit.
TENSION_COLORMAP = (
    (0.00, (0.267, 0.005, 0.329)),  # #440154
    (0.25, (0.231, 0.322, 0.545)),  # #3b528b
    (0.50, (0.129, 0.569, 0.549)),  # #21918c
    (0.75, (0.369, 0.788, 0.384)),  # #5ec962
    (1.00, (0.992, 0.906, 0.145)),  # #fde725
)
#: Marker line widths and sizes [m], colours RGBA.
CABLE_WIDTH_M = 0.02
OUTLINE_WIDTH_M = 0.03
ANCHOR_SIZE_M = 0.08
LABEL_SIZE_M = 0.12
FLOOR_MARGIN_M = 0.5
FLOOR_THICKNESS_M = 0.01
PLATFORM_RGBA = (0.2, 0.6, 1.0, 1.0)
COCKPIT_RGBA = (0.6, 0.6, 0.65, 0.45)
ANCHOR_RGBA = (0.9, 0.3, 0.2, 1.0)
FLOOR_RGBA = (0.5, 0.5, 0.5, 0.35)
CEILING_RGBA = (0.7, 0.7, 0.7, 0.8)
LABEL_RGBA = (1.0, 1.0, 1.0, 1.0)


def tension_colors(tensions: np.ndarray, t_min: float, t_max: float) -> np.ndarray:
    """(..., n) tensions [N] → (..., n, 4) RGBA (float32) on `TENSION_COLORMAP`."""
    u = np.clip((np.asarray(tensions, dtype=float) - t_min) / (t_max - t_min), 0.0, 1.0)
    stops = np.array([s for s, _ in TENSION_COLORMAP])
    rgb = np.stack([np.interp(u, stops, [c[i] for _, c in TENSION_COLORMAP]) for i in range(3)], axis=-1)
    return np.concatenate([rgb, np.ones(u.shape + (1,))], axis=-1).astype(np.float32)


def _outline(rig: Rig) -> np.ndarray:
    """The platform's distinct attachment points in {P}, closed (m + 1, 3)."""
    from ..model.rig import distinct_point_indices

    uniq = distinct_point_indices(rig.attachments)
    return np.asarray(rig.attachments)[uniq + uniq[:1]]


def moving_markers(track: Track, rig: Rig, idx: np.ndarray, t_min: float, t_max: float) -> list[MarkerSpec]:
    """The markers of `/vss/markers` at the samples `idx`: cables coloured by tension (both
    vertices of a cable share its colour), platform outline and cockpit box frame-locked."""
    from ..physics.kinematics import platform_points_from_transforms
    from ..physics.transforms import rotations_from_quaternions, transforms_from_rotations

    P = platform_points_from_transforms(rig, transforms_from_rotations(rotations_from_quaternions(track.q[idx]), track.p[idx]))
    K = idx.size
    cables = np.stack([np.broadcast_to(rig.anchors, P.shape), P], axis=2).reshape(K, -1, 3)
    colors = np.repeat(tension_colors(track.tensions[idx], t_min, t_max), 2, axis=1)
    box = rig.file.safety.body_box
    return [
        MarkerSpec(ns="cables", id=0, type=LINE_LIST, frame_id=BASE_FRAME, scale=(CABLE_WIDTH_M, 0.0, 0.0),
                   color=(1.0, 1.0, 1.0, 1.0), points=cables, colors=colors),
        MarkerSpec(ns="platform", id=1, type=LINE_STRIP, frame_id=PLATFORM_FRAME, scale=(OUTLINE_WIDTH_M, 0.0, 0.0),
                   color=PLATFORM_RGBA, points=_outline(rig), frame_locked=True),
        MarkerSpec(ns="cockpit", id=2, type=CUBE, frame_id=PLATFORM_FRAME, scale=tuple(2.0 * np.asarray(box.half_extents_m)),
                   color=COCKPIT_RGBA, pose=(*box.center_m, 0.0, 0.0, 0.0, 1.0), frame_locked=True),
    ]


def static_markers(rig: Rig) -> list[MarkerSpec]:
    """The markers of `/vss/scene`: anchors and their labels, floor slab, ceiling outline."""
    from ..model.rig import distinct_point_indices
    from ..verification.interference import floor_and_ceiling

    anchors = np.asarray(rig.anchors)
    uniq = distinct_point_indices(anchors)
    floor, ceiling = floor_and_ceiling(rig.file.safety, anchors)
    lo, hi = anchors[:, :2].min(axis=0) - FLOOR_MARGIN_M, anchors[:, :2].max(axis=0) + FLOOR_MARGIN_M
    mid, size = (lo + hi) / 2, hi - lo
    rect = np.array([[lo[0], lo[1]], [hi[0], lo[1]], [hi[0], hi[1]], [lo[0], hi[1]], [lo[0], lo[1]]])
    markers = [
        MarkerSpec(ns="anchors", id=0, type=SPHERE_LIST, frame_id=BASE_FRAME, scale=(ANCHOR_SIZE_M,) * 3, color=ANCHOR_RGBA,
                   points=anchors[uniq]),
        MarkerSpec(ns="floor", id=1, type=CUBE, frame_id=BASE_FRAME, scale=(size[0], size[1], FLOOR_THICKNESS_M), color=FLOOR_RGBA,
                   pose=(mid[0], mid[1], floor - FLOOR_THICKNESS_M / 2, 0.0, 0.0, 0.0, 1.0)),
        MarkerSpec(ns="ceiling", id=2, type=LINE_STRIP, frame_id=BASE_FRAME, scale=(OUTLINE_WIDTH_M, 0.0, 0.0), color=CEILING_RGBA,
                   points=np.column_stack([rect, np.full(len(rect), ceiling)])),
    ]
    for j, i in enumerate(uniq):
        a = anchors[i]
        markers.append(MarkerSpec(ns="anchor_labels", id=j, type=TEXT_VIEW_FACING, frame_id=BASE_FRAME, scale=(0.0, 0.0, LABEL_SIZE_M),
                                  color=LABEL_RGBA, pose=(a[0], a[1], a[2] + 1.5 * ANCHOR_SIZE_M, 0.0, 0.0, 0.0, 1.0), text=f"B{j + 1}"))
    return markers


def rider_point(rig: Rig) -> np.ndarray:
    """The rider point in {P} [m] (the origin of `vss_rider`)."""
    return np.asarray(rig.file.safety.rider_point_m, dtype=float)


def rider_g(track: Track, rig: Rig) -> np.ndarray:
    """(K, 3) the rider's G in the rider frame [g], as the verification computes it."""
    from ..physics.transforms import rotations_from_quaternions
    from ..verification.safety import rider_g_from_samples

    R = rotations_from_quaternions(track.q)
    return rider_g_from_samples(R, track.omega, track.a, track.alpha, rider_point(rig), rig.gravity)
