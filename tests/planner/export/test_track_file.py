"""MCAP contract: determinism, our own reader, and two readers written by others."""

import json
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from planner.base.errors import VerificationError
from planner.export import bundle_mcap_bytes, read_bundle, verify_mcap, write_bundle
from tests.conftest import ROOT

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
        assert counts["/tf"] > 0 and counts["/vss/markers"] > 0


def _node_ready() -> bool:
    if shutil.which("node") is None:
        pytest.skip("node is not installed")  # .ci/run installs it; a dev box may not have it
    if not (NODE_DIR / "node_modules" / "@mcap" / "core").is_dir():
        subprocess.run(["npm", "ci", "--prefix", str(NODE_DIR), "--no-audit", "--no-fund"], check=True, capture_output=True, timeout=600)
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
        assert ch["/vss/markers"]["first"]["markers"][0]["ns"] == "cables"
        assert len(ch["/vss/markers"]["first"]["markers"][0]["points"]) == 18
        assert set(out["attachments"]) == {"ride.json", "rig.json", "verification.json"}
        assert "vss" in out["metadata"]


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
