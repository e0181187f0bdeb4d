"""Workspace maps against independent oracles: linprog margins at the corners of the
acceleration box, brute-force distances, and the nesting of workspaces as limits tighten."""

import itertools
import json

import numpy as np
import pytest
from scipy.optimize import linprog

from planner.base.errors import InputError
from planner.physics.kinematics import lengths_from_transforms, structure_matrices_from_transforms
from planner.physics.statics import required_wrenches
from planner.physics.transforms import poses_from_poses_deg, transforms_from_poses
from planner.tools.workspace import default_bounds, plot_workspace, workspace_map
from planner.verification.interference import point_box_distances
from tests.planner.cli.test_snapshots import vss

#: A box around the paper rig's workspace with some of its outside (coarse grids stay quick).
BOUNDS = [[-1.3, 1.3], [-1.2, 1.4], [0.2, 2.9]]


def _lp_margin(S, w, lo, hi):
    """max δ s.t. S t = w, lo + δ ≤ t ≤ hi − δ (scipy HiGHS), the oracle of `test_feasibility`."""
    n = S.shape[1]
    c = np.zeros(n + 1)
    c[-1] = -1.0
    A_ub = np.block([[-np.eye(n), np.ones((n, 1))], [np.eye(n), np.ones((n, 1))]])
    b_ub = np.concatenate([-np.full(n, lo), np.full(n, hi)])
    r = linprog(c, A_ub=A_ub, b_ub=b_ub, A_eq=np.hstack([S, np.zeros((6, 1))]), b_eq=w, bounds=[(None, None)] * (n + 1), method="highs")
    assert r.status == 0
    return -r.fun


def _transform(p, ori_deg):
    return transforms_from_poses(poses_from_poses_deg(np.r_[p, ori_deg]))


@pytest.fixture(scope="module")
def ws_static(rig):
    return workspace_map(rig, grid=14, bounds=BOUNDS)


@pytest.fixture(scope="module")
def ws_accel(rig):
    return workspace_map(rig, grid=14, bounds=BOUNDS, accel_m_s2=1.5, angular_accel_rad_s2=1.0, orientation_deg=(10, 5, -5))


def _points(ws, rng, n):
    idx = np.stack([rng.integers(0, k, n) for k in ws.shape], axis=1)
    return idx, np.stack([ws.axes[i][idx[:, i]] for i in range(3)], axis=1)


def test_static_margin_equals_linprog(rig, ws_static, rng):
    lim = rig.limits
    idx, pts = _points(ws_static, rng, 25)
    for (i, j, k), p in zip(idx, pts):
        T = _transform(p, (0, 0, 0))
        S = structure_matrices_from_transforms(rig, T)
        oracle = _lp_margin(S, required_wrenches(rig, T), lim.tension_min_N, lim.tension_max_N)
        assert ws_static.tension_margin_N[i, j, k] == pytest.approx(oracle, abs=1e-6 * lim.tension_max_N)


def test_acceleration_box_margin_is_the_worst_corner_by_linprog(rig, ws_accel, rng):
    """Where the pose at rest keeps the margin, the map's margin is the least linprog margin
    over all 2⁶ corners of the (a, α) box: exact, not sampled."""
    lim = rig.limits
    live = np.argwhere(ws_accel.tension_margin_N > -1e9)
    feasible_at_rest = [tuple(v) for v in live]
    rng.shuffle(feasible_at_rest)
    checked = 0
    for i, j, k in feasible_at_rest:
        p = np.array([ws_accel.axes[0][i], ws_accel.axes[1][j], ws_accel.axes[2][k]])
        T = _transform(p, ws_accel.orientation_deg)
        S = structure_matrices_from_transforms(rig, T)
        rest = _lp_margin(S, required_wrenches(rig, T), lim.tension_min_N, lim.tension_max_N)
        if rest < 0:
            continue
        worst = min(
            _lp_margin(S, required_wrenches(rig, T, acc=1.5 * np.array(s[:3]), alpha=1.0 * np.array(s[3:])), lim.tension_min_N, lim.tension_max_N)
            for s in itertools.product((-1.0, 1.0), repeat=6)
        )
        assert ws_accel.tension_margin_N[i, j, k] == pytest.approx(worst, abs=1e-6 * lim.tension_max_N)
        assert worst < rest  # the box costs margin
        checked += 1
        if checked == 4:
            break
    assert checked == 4


def test_workspaces_nest_as_limits_tighten(rig):
    maps = [workspace_map(rig, grid=12, bounds=BOUNDS, accel_m_s2=A, margin_N=m) for A, m in ((0, 0), (1.0, 0), (1.0, 50), (2.0, 50))]
    for loose, tight in zip(maps, maps[1:]):
        assert not np.any(tight.feasible & ~loose.feasible)
        assert tight.volume_m3 < loose.volume_m3
    assert maps[-1].volume_m3 > 0


def test_lengths_and_clearances_agree_with_brute_force(rig, rng):
    sf = rig.file.safety
    lim = rig.limits
    box_c, box_h = np.array(sf.body_box.center_m), np.array(sf.body_box.half_extents_m)
    ws_static = workspace_map(rig, grid=16)  # the whole anchor box: cables do reach the body there
    near = np.argwhere(ws_static.clearances_m["cable_body"] < sf.clearance_m + 0.02)
    assert len(near) > 0 and ws_static.failing()["cable_body"].any()
    idx = np.concatenate([near[rng.choice(len(near), 15, replace=False)], _points(ws_static, rng, 25)[0]])
    pts = np.stack([ws_static.axes[a][idx[:, a]] for a in range(3)], axis=1)
    s = np.linspace(0.0, 1.0, 4001)
    exact = 0
    for (i, j, k), p in zip(idx, pts):
        T = _transform(p, (0, 0, 0))
        L = lengths_from_transforms(rig, T)
        assert ws_static.length_slack_m[i, j, k] == pytest.approx(min((L - lim.length_min_m).min(), (lim.length_max_m - L).min()))
        # each cable, less the excluded length at its attachment, sampled densely, against the box in {P}
        P = rig.attachments @ T[:3, :3].T + T[:3, 3]
        best = np.inf
        for c in range(rig.n_cables):
            a_P = rig.attachments[c]
            b_P = T[:3, :3].T @ (rig.anchors[c] - T[:3, 3])
            start = a_P + min(sf.attachment_exclusion_m, L[c]) / L[c] * (b_P - a_P)
            seg = start[None] + s[:, None] * (b_P - start)[None]
            best = min(best, point_box_distances(seg, box_c, box_h).min())
        got = ws_static.clearances_m["cable_body"][i, j, k]
        if best <= sf.clearance_m + 1e-3:  # where it matters the value is exact
            assert got == pytest.approx(best, abs=2e-3)
            exact += 1
        else:
            assert got > sf.clearance_m
        corners = np.array(list(itertools.product((-1, 1), repeat=3))) * box_h + box_c
        zs = np.r_[(corners @ T[:3, :3].T + T[:3, 3])[:, 2], P[:, 2]]
        assert ws_static.clearances_m["floor"][i, j, k] == pytest.approx(zs.min() - rig.anchors[:, 2].min())
        assert ws_static.clearances_m["ceiling"][i, j, k] == pytest.approx(rig.anchors[:, 2].max() - zs.max())
    assert exact >= 5


def test_low_poses_fail_on_the_floor_with_the_attachments(rig):
    """The lower attachment hangs 0.2 m below P: holding P 0.1 m above the floor puts it
    through the floor, although the cockpit box itself clears it."""
    ws = workspace_map(rig, grid=(1, 1, 1), bounds=[[-0.05, 0.05], [-0.05, 0.05], [0.05, 0.15]])
    assert ws.clearances_m["floor"][0, 0, 0] == pytest.approx(0.1 - 0.2)
    assert not ws.feasible[0, 0, 0] and ws.failing()["floor"][0, 0, 0]


def test_summary_volume_and_plot(rig, ws_static, tmp_path):
    s = ws_static.summary()
    assert s["volume_m3"] == pytest.approx(ws_static.feasible.sum() * np.prod([(b - a) / 14 for a, b in BOUNDS]))
    assert 0 < s["volume_m3"] <= s["wrench_feasible_volume_m3"] + 1e-12
    assert s["points"] == 14**3 and sum(s["failing_points"].values()) >= s["points"] - s["feasible_points"]
    png = plot_workspace(ws_static, tmp_path / "ws.png")
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    z = np.load(ws_static.save_npz(tmp_path / "ws.npz"))
    assert np.array_equal(z["feasible"], ws_static.feasible) and json.loads(str(z["summary"]))["volume_m3"] == s["volume_m3"]


def test_default_bounds_are_the_anchor_box(rig):
    b = default_bounds(rig)
    np.testing.assert_allclose(b[:, 0], rig.anchors.min(axis=0))
    np.testing.assert_allclose(b[:, 1], rig.anchors.max(axis=0))


@pytest.mark.parametrize("kw, where", [({"grid": 0}, "grid"), ({"grid": (4, 4, 0)}, "grid"), ({"orientation_deg": (0, 0, 400)}, "orientation_deg[2]"),
                                       ({"accel_m_s2": -1}, "accel_m_s2"), ({"margin_N": float("nan")}, "margin_N"),
                                       ({"bounds": [[1, 0], [0, 1], [0, 1]]}, "bounds_m"),
                                       ({"bounds": [[-1e308, 1e308], [0, 1], [0, 1]]}, "bounds_m[0][0]")])
def test_bad_input_is_named(rig, kw, where):
    with pytest.raises(InputError) as e:
        workspace_map(rig, **kw)
    assert e.value.location == where


def test_cli_workspace(tmp_path):
    png = tmp_path / "w.png"
    out = json.loads(vss("workspace", "--grid", "12", "--accel", "1", "--orientation", "10", "0", "0",
                         "--plot", str(png), "--npz", str(tmp_path / "w.npz"), "--json").stdout)
    assert out["grid"] == [12, 12, 12] and out["volume_m3"] > 0 and out["orientation_deg"] == [10.0, 0.0, 0.0]
    assert png.is_file() and (tmp_path / "w.npz").is_file()
    text = vss("workspace", "--grid", "8", "--plot", "-").stdout
    assert "volume [m³]" in text and "computed in [s]" in text
    bad = vss("workspace", "--grid", "0", "--plot", "-", check=False)
    assert bad.returncode == 2 and "grid" in bad.stderr


def test_single_cell_axes_have_their_volume_and_plot(rig, tmp_path):
    """One cell per axis still has its volume, and a 1×n slice plots (no contour there)."""
    ws = workspace_map(rig, grid=(1, 3, 3), bounds=[[-0.1, 0.1], [-0.3, 0.3], [0.0, 0.3]])
    assert ws.cell_m3 == pytest.approx(0.2 * 0.2 * 0.1)
    assert ws.summary()["bounds_m"] == [[-0.1, 0.1], [-0.3, 0.3], [0.0, 0.3]]
    assert ws.failing()["floor"].any()  # the low cells: a mixed slice
    assert plot_workspace(ws, tmp_path / "one.png").stat().st_size > 0
    one = workspace_map(rig, grid=1, bounds=[[-0.1, 0.1], [-0.1, 0.1], [1.4, 1.6]])
    assert one.feasible.all() and one.volume_m3 == pytest.approx(0.2 * 0.2 * 0.2)


def test_spec_refuses_reversed_bounds():
    from pydantic import ValidationError

    from planner.tools.workspace import WorkspaceSpec

    with pytest.raises(ValidationError, match="min < max"):
        WorkspaceSpec(bounds_m=((0, 1), (1, 0), (0, 1)))


def test_artifacts_get_the_umask_mode(ws_static, tmp_path):
    import os
    import stat

    from planner.tools.workspace import plot_workspace

    old = os.umask(0o022)
    try:
        files = [plot_workspace(ws_static, tmp_path / "a" / "ws.png"), ws_static.save_npz(tmp_path / "b" / "ws.npz")]
    finally:
        os.umask(old)
    assert [stat.S_IMODE(f.stat().st_mode) for f in files] == [0o644, 0o644]
