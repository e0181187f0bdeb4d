"""What Foxglove shows: tension-coloured cables, the frame-locked cockpit, the static scene and
/tf_static, rider G; and the shipped layout names only topics and fields a track file has."""

import json
import re
from pathlib import Path

import numpy as np
import pytest

from planner.export import write_bundle
from planner.export.scene import TENSION_COLORMAP, tension_colors
from tests.conftest import ROOT

LAYOUT = ROOT / "docs" / "foxglove" / "vss-layout.json"


@pytest.fixture(scope="module")
def sine(compiled_rides, tmp_path_factory):
    c = compiled_rides["paper_5_3_sine"]
    return c, write_bundle(c.bundle, tmp_path_factory.mktemp("scene") / "sine.mcap")


def _messages(path) -> dict[str, list]:
    """Every message of every topic, decoded with the file's own definitions (rosbags)."""
    from rosbags.highlevel import AnyReader

    out: dict[str, list] = {}
    with AnyReader([Path(path)]) as reader:
        for con, ts, raw in reader.messages():
            out.setdefault(con.topic, []).append((ts, reader.deserialize(raw, con.msgtype)))
    return out


@pytest.fixture(scope="module")
def decoded(sine):
    return _messages(sine[1])


def test_colormap_ends_and_clips():
    lo, hi = TENSION_COLORMAP[0][1], TENSION_COLORMAP[-1][1]
    c = tension_colors(np.array([[10.0, 20.0, 2500.0, 3000.0, 1260.0]]), 20.0, 2500.0)
    np.testing.assert_allclose(c[0, :2, :3], [lo, lo], atol=1e-6)
    np.testing.assert_allclose(c[0, 2:4, :3], [hi, hi], atol=1e-6)
    np.testing.assert_allclose(c[0, 4, :3], TENSION_COLORMAP[2][1], atol=1e-6)  # the middle stop
    assert c.dtype == np.float32 and np.all(c[..., 3] == 1)


def test_cables_are_coloured_by_tension_and_the_cockpit_is_frame_locked(sine, decoded):
    c, _ = sine
    lim = c.bundle.limits
    t_ns = np.round(c.track.t * 1e9).astype(np.int64)
    rig = c.rig
    box = rig.file.safety.body_box
    for ts, msg in decoded["/vss/markers"][::7]:
        k = int(np.searchsorted(t_ns, ts))
        cables, platform, cockpit = msg.markers
        assert (cables.ns, cables.header.frame_id, cables.frame_locked) == ("cables", "vss_base", False)
        colors = np.array([[x.r, x.g, x.b, x.a] for x in cables.colors])
        expect = np.repeat(tension_colors(c.track.tensions[k], lim["tension_min_N"], lim["tension_max_N"]), 2, axis=0)
        np.testing.assert_allclose(colors, expect, atol=1e-6)
        pts = np.array([[p.x, p.y, p.z] for p in cables.points])
        np.testing.assert_allclose(pts[0::2], rig.anchors, atol=1e-12)
        np.testing.assert_allclose(np.linalg.norm(pts[0::2] - pts[1::2], axis=1), c.track.lengths[k], atol=1e-9)
        for m in (platform, cockpit):
            assert m.header.frame_id == "vss_platform" and m.frame_locked
        assert cockpit.type == 1 and [cockpit.scale.x, cockpit.scale.y, cockpit.scale.z] == [2 * h for h in box.half_extents_m]
        assert [cockpit.pose.position.x, cockpit.pose.position.y, cockpit.pose.position.z] == box.center_m


def test_static_scene_and_tf_static(sine, decoded):
    c, _ = sine
    (ts, scene), = decoded["/vss/scene"]
    (ts2, tf), = decoded["/tf_static"]
    assert ts == ts2 == decoded["/vss/cables"][0][0]
    by_ns = {}
    for m in scene.markers:
        by_ns.setdefault(m.ns, []).append(m)
    anchors = np.array([[p.x, p.y, p.z] for p in by_ns["anchors"][0].points])
    assert anchors.shape == (6, 3) and {tuple(a) for a in anchors} == {tuple(a) for a in c.rig.anchors}
    assert [m.text for m in by_ns["anchor_labels"]] == [f"B{i}" for i in range(1, 7)]
    floor, = by_ns["floor"]
    assert floor.pose.position.z + floor.scale.z / 2 == pytest.approx(c.rig.anchors[:, 2].min())
    assert {p.z for p in by_ns["ceiling"][0].points} == {c.rig.anchors[:, 2].max()}
    (t,) = tf.transforms
    assert (t.header.frame_id, t.child_frame_id) == ("vss_platform", "vss_rider")
    assert [t.transform.translation.x, t.transform.translation.y, t.transform.translation.z] == c.rig.file.safety.rider_point_m


def test_rider_g_is_what_verification_bounds(sine, decoded):
    c, _ = sine
    msgs = decoded["/vss/rider"]
    assert len(msgs) == c.track.n_samples and msgs[0][1].header.frame_id == "vss_rider"
    G = np.array([[m.vector.x, m.vector.y, m.vector.z] for _, m in msgs])
    np.testing.assert_allclose(G[0], [0, 0, 9.81 / 9.80665], atol=1e-9)  # at rest: +1 g up
    peak = c.verification["safety"]["peak_g"]
    for i, ax in enumerate("xyz"):
        np.testing.assert_allclose([G[:, i].min(), G[:, i].max()], peak[ax], atol=1e-12)


PATH = re.compile(r"^(/[A-Za-z0-9_/]+)\.([A-Za-z0-9_.\[\]]+)$")


def _resolve(msg, fields: str):
    for part in fields.split("."):
        m = re.fullmatch(r"([A-Za-z_]\w*)(?:\[(\d+)\])?", part)
        assert m, f"unsupported path part {part!r}"
        msg = getattr(msg, m.group(1))
        if m.group(2) is not None:
            msg = msg[int(m.group(2))]
    return msg


def test_the_foxglove_layout_names_only_what_a_track_file_has(sine, decoded):
    """Every topic and message path the layout uses exists in a compiled file and is a number;
    the 3D panel's frame is one of /tf's or /tf_static's frames."""
    layout = json.loads(LAYOUT.read_text())
    frames = {f for topic in ("/tf", "/tf_static") for _, m in decoded[topic][:1]
              for t in m.transforms for f in (t.header.frame_id, t.child_frame_id)}
    panels = layout["configById"]
    used = set()
    for pid, cfg in panels.items():
        if pid.startswith("3D!"):
            assert cfg["followTf"] == "vss_base" and cfg["followTf"] in frames
            for topic in cfg["topics"]:
                assert topic in decoded, f"{pid}: no topic {topic}"
                used.add(topic)
            for key in cfg.get("transforms", {}):
                assert key.removeprefix("frame:") in frames | {"vss_rider"}
        elif pid.startswith("Plot!"):
            for p in cfg["paths"]:
                m = PATH.match(p["value"])
                assert m, p["value"]
                topic, fields = m.groups()
                assert topic in decoded, f"{pid}: no topic {topic}"
                value = _resolve(decoded[topic][-1][1], fields)
                assert isinstance(value, (float, int, np.floating)), p["value"]
                used.add(topic)
    assert {"/vss/markers", "/vss/scene", "/vss/cables", "/vss/rider"} <= used
    # the layout's tree names exactly its panels
    def leaves(node):
        return [node] if isinstance(node, str) else leaves(node["first"]) + leaves(node["second"])
    assert sorted(leaves(layout["layout"])) == sorted(panels)
    labels = [p["label"] for p in panels["Plot!tensions"]["paths"]]
    assert labels == list(sine[0].bundle.cable_names)
