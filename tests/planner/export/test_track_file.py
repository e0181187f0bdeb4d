"""MCAP contract: determinism, our own reader, and two readers written by others."""

import json
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from planner.base.errors import VerificationError
from planner.export import bundle_mcap_bytes, read_bundle, verify_mcap, write_bundle
from tests.conftest import ROOT, npm_ci_once

NODE_DIR = ROOT / "tests" / "node"


@pytest.fixture(scope="module")
def exported(compiled_rides, tmp_path_factory):
    d = tmp_path_factory.mktemp("mcap")
    return {name: (c, write_bundle(c.bundle, d / f"{name}.mcap")) for name, c in compiled_rides.items()}


def test_same_inputs_give_identical_bytes(compiled_rides, tmp_path):
    from planner.model.ride import load_ride
    from planner.pipeline.compile import compile_ride

    a = write_bundle(compile_ride(load_ride(ROOT / "rides" / "car_braking.yaml")).bundle, tmp_path / "a.mcap").read_bytes()
    b = write_bundle(compiled_rides["car_braking"].bundle, tmp_path / "b.mcap").read_bytes()
    assert a == b


def test_metadata_and_attachments(exported):
    from mcap.reader import make_reader

    c, path = exported["paper_5_3_sine"]
    with open(path, "rb") as f:
        r = make_reader(f, validate_crcs=True)
        assert r.get_header().profile == "ros2"
        meta = {m.name: m.metadata for m in r.iter_metadata()}["vss"]
        atts = {a.name: a.data for a in r.iter_attachments()}
    for key in ("rig", "limits", "ride_sha256", "planner_version", "output_rate_hz", "verification"):
        assert isinstance(meta[key], str)
    assert set(json.loads(meta["rig"])) >= {"name", "cables", "mass_kg", "cg_m", "inertia_kg_m2", "limits"}
    assert json.loads(meta["limits"]) == c.limits.to_dict()
    assert json.loads(meta["verification"])["ok"] is True
    assert set(atts) == {"ride.json", "rig.json", "verification.json"}
    assert json.loads(atts["ride.json"])["name"] == "paper_5_3_sine"


def test_round_trip_and_reverify(exported):
    c, path = exported["car_chicane"]
    back = read_bundle(path)
    tr = back.track
    assert (back.rig_doc, back.limits, back.ride_doc, back.ride_sha256, back.planning, back.cable_names) == (
        c.bundle.rig_doc, c.bundle.limits, c.bundle.ride_doc, c.bundle.ride_sha256, c.bundle.planning, c.bundle.cable_names)
    assert back.verification == json.loads(json.dumps(c.verification))
    np.testing.assert_array_equal(tr.lengths, c.track.lengths)
    np.testing.assert_array_equal(tr.tensions, c.track.tensions)
    np.testing.assert_array_equal(tr.q, c.track.q)
    assert verify_mcap(path)["ok"]


def test_unverified_track_is_never_exported(compiled_rides):
    c = compiled_rides["car_chicane"]
    with pytest.raises(VerificationError):
        bundle_mcap_bytes(c.bundle.with_verification(dict(c.verification, ok=False)))
    with pytest.raises(VerificationError, match="not verified"):
        bundle_mcap_bytes(c.bundle.with_verification({}))


def test_rosbags_reads_every_message(exported):
    from rosbags.highlevel import AnyReader

    for name, (c, path) in exported.items():
        counts: dict[str, int] = {}
        with AnyReader([Path(path)]) as reader:
            for con, ts, raw in reader.messages():
                msg = reader.deserialize(raw, con.msgtype)
                counts[con.topic] = counts.get(con.topic, 0) + 1
                if con.topic == "/vss/cables" and counts[con.topic] == 11:
                    k = 10
                    assert ts == int(round(c.track.t[k] * 1e9))
                    np.testing.assert_array_equal(msg.position, c.track.lengths[k])
                    np.testing.assert_array_equal(msg.effort, c.track.tensions[k])
                    assert list(msg.name) == [f"cable_{i}" for i in range(1, 10)]
        K = c.track.n_samples
        assert counts["/vss/cables"] == counts["/vss/pose"] == counts["/vss/twist"] == counts["/vss/accel"] == K
        assert counts["/tf"] > 0 and counts["/vss/markers"] > 0 and counts["/vss/rider"] == K
        assert counts["/tf_static"] == counts["/vss/scene"] == 1


#: The ROS 2 distributions whose message layouts the files have (rosbags' type stores): Humble
#: and every one since. (Foxy's and Galactic's, both past their end of life, lack two fields of
#: visualization_msgs/Marker that Humble added: their type stores cannot decode the markers.)
DISTROS = ("ROS2_HUMBLE", "ROS2_IRON", "ROS2_JAZZY", "ROS2_KILTED", "ROS2_LYRICAL")
#: ... and those with type hashes (RIHS01, since Iron), which rosbag2 compares with a file's
HASHED_DISTROS = DISTROS[1:]


def test_schema_texts_are_the_definitions_of_humble_and_later_distros():
    """Every type our schema texts define has the fields (names, types, order) of the own
    definitions of ROS 2 Humble, Iron, Jazzy, Kilted and Lyrical; the type hashes (RIHS01) of
    our texts are those of every distro that has them."""
    from rosbags.typesys import Stores, get_typestore, get_types_from_msg

    from planner.export.ros_msgs import SCHEMAS

    ours = {}
    for name, text in SCHEMAS.items():
        ours |= get_types_from_msg(text, name)
    mine = get_typestore(Stores.EMPTY)
    mine.register(ours)
    for distro in DISTROS:
        store = get_typestore(getattr(Stores, distro))
        for typ, (_, fields) in ours.items():
            assert fields == store.fielddefs[typ][1], f"{typ} differs from {distro}"
        if distro in HASHED_DISTROS:
            for name in SCHEMAS:
                assert mine.hash_rihs01(name) == store.hash_rihs01(name), f"{name} on {distro}"


def _decode_with_distro_stores(path, stride: int) -> dict[str, int]:
    """Decode the messages of every topic (every `stride`-th, and each topic's last) with the
    type stores of every DISTROS, not the file's definitions: what `ros2 topic echo` or RViz2
    on those distros do with the bytes `ros2 bag play` republishes."""
    from rosbags.highlevel import AnyReader
    from rosbags.typesys import Stores, get_typestore

    stores = [get_typestore(getattr(Stores, d)) for d in DISTROS]
    counts: dict[str, int] = {}
    with AnyReader([Path(path)]) as reader:
        last = {}
        for con, _, raw in reader.messages():
            n = counts[con.topic] = counts.get(con.topic, 0) + 1
            last[con.topic] = (con.msgtype, raw)
            if (n - 1) % stride == 0:
                for st in stores:
                    st.deserialize_cdr(raw, con.msgtype)
        for msgtype, raw in last.values():
            for st in stores:
                st.deserialize_cdr(raw, msgtype)
    return counts


def test_every_topic_decodes_with_the_type_stores_of_humble_and_later_distros(exported):
    """Every message of two rides, every 97th of the others (each topic's first and last included)."""
    for name, (c, path) in exported.items():
        counts = _decode_with_distro_stores(path, 1 if name in ("paper_5_3_sine", "car_braking") else 97)
        assert counts["/vss/markers"] > 0 and counts["/vss/cables"] == c.track.n_samples


def _node_ready() -> bool:
    if shutil.which("node") is None:
        pytest.skip("node is not installed")  # .ci/run installs it; a dev box may not have it
    npm_ci_once(NODE_DIR)
    return True


@pytest.mark.node
def test_foxglove_typescript_reader_decodes_every_message(exported):
    _node_ready()
    for name, (c, path) in exported.items():
        p = subprocess.run(["node", str(NODE_DIR / "read_mcap.mjs"), str(path)], capture_output=True, text=True, timeout=300)
        assert p.returncode == 0, p.stderr
        out = json.loads(p.stdout)
        assert out["profile"] == "ros2"
        ch = out["channels"]
        K = c.track.n_samples
        assert ch["/vss/cables"]["count"] == K and ch["/vss/pose"]["count"] == K
        assert ch["/vss/cables"]["schema"] == "sensor_msgs/msg/JointState"
        first = ch["/vss/cables"]["first"]
        np.testing.assert_allclose(first["position"], c.track.lengths[0], rtol=0, atol=0)
        np.testing.assert_allclose(first["effort"], c.track.tensions[0], rtol=0, atol=0)
        last_pose = ch["/vss/pose"]["last"]["pose"]["position"]
        np.testing.assert_allclose([last_pose["x"], last_pose["y"], last_pose["z"]], c.track.p[-1])
        first = ch["/vss/markers"]["first"]["markers"]
        assert [m["ns"] for m in first] == ["cables", "platform", "cockpit"]
        assert len(first[0]["points"]) == len(first[0]["colors"]) == 18 and first[2]["frame_locked"] is True
        assert ch["/vss/rider"]["count"] == K and ch["/vss/rider"]["schema"] == "geometry_msgs/msg/Vector3Stamped"
        assert ch["/tf_static"]["count"] == ch["/vss/scene"]["count"] == 1
        assert ch["/tf_static"]["first"]["transforms"][0]["child_frame_id"] == "vss_rider"
        assert set(out["attachments"]) == {"ride.json", "rig.json", "verification.json"}
        assert {"vss", "rosbag2"} <= set(out["metadata"]) and "serialized_metadata" in out["metadata"]["rosbag2"]


@pytest.mark.parametrize("umask, mode", [(0o022, 0o644), (0o027, 0o640), (0o077, 0o600)])
def test_written_files_honour_the_umask(tmp_path, umask, mode):
    """Not mkstemp's 0600: a player running as another user (or in a container) can read the
    track; the umask decides, as for any file a program creates."""
    import os
    import stat

    from planner.export import write_atomic

    old = os.umask(umask)
    try:
        p = write_atomic(tmp_path / "sub" / "t.mcap", b"x")
        q = write_atomic(p, b"yy")  # replacing an existing file
    finally:
        os.umask(old)
    assert stat.S_IMODE(q.stat().st_mode) == mode and q.read_bytes() == b"yy"
    assert [f.name for f in p.parent.iterdir()] == ["t.mcap"]  # no temp file left


def test_chunks_are_cut_at_sample_boundaries(exported):
    """No two chunks overlap in [message_start_time, message_end_time] and no instant's
    messages are split across chunks (`mcap info` reports no overlapping chunks)."""
    from tests.planner.export.test_writer import assert_chunks_cut_at_samples, chunk_ranges

    many = 0
    for name, (c, path) in exported.items():
        ranges = chunk_ranges(path)
        assert_chunks_cut_at_samples(ranges)
        many += len(ranges) > 1
    assert many >= 2  # the longer rides have several chunks
