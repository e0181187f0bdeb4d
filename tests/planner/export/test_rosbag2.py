"""What rosbag2 reads besides the messages: the `rosbag2` metadata record, channel metadata, a
fixed start time, and a file that rosbag2 tools rewrote (no `vss` metadata, no attachments)."""

import shutil
from pathlib import Path

import numpy as np
import pytest
import yaml

from planner.base.errors import InputError
from planner.export import bundle_mcap_bytes, read_bundle, verify_mcap

START = 1_700_000_000_123_456_789


@pytest.fixture(scope="module")
def braking(compiled_rides):
    return compiled_rides["car_braking"]


@pytest.fixture(scope="module")
def files(braking, tmp_path_factory):
    d = tmp_path_factory.mktemp("rosbag2")
    out = {}
    for name, start in (("zero", 0), ("fixed", START)):
        out[name] = d / f"{name}.mcap"
        out[name].write_bytes(bundle_mcap_bytes(braking.bundle, start_time_ns=start))
    return out


def _summary(path):
    from mcap.reader import make_reader

    with open(path, "rb") as f:
        r = make_reader(f, validate_crcs=True)
        s = r.get_summary()
        meta = {m.name: m.metadata for m in r.iter_metadata()}
    return s, meta


def _as_int(v, unsigned=False):
    assert isinstance(v, int) and not isinstance(v, bool), v
    assert not unsigned or v >= 0
    return v


def decode_bag_metadata(node: dict) -> dict:
    """rosbag2_storage's YAML::convert<BagMetadata>::decode (Jazzy, yaml.hpp), key by key with
    the type each `.as<T>()` asks for: a missing key or a wrong type fails as rosbag2 throws."""
    version = _as_int(node["version"])
    assert version == 9
    assert isinstance(node["storage_identifier"], str)
    _as_int(node["duration"]["nanoseconds"], unsigned=True)
    _as_int(node["starting_time"]["nanoseconds_since_epoch"], unsigned=True)
    _as_int(node["message_count"], unsigned=True)
    assert isinstance(node["topics_with_message_count"], list)
    for t in node["topics_with_message_count"]:
        tm = t["topic_metadata"]
        for k in ("name", "type", "serialization_format", "type_description_hash"):
            assert isinstance(tm[k], str), k
        assert isinstance(tm["offered_qos_profiles"], list)  # version >= 9: a sequence of QoS maps
        for q in tm["offered_qos_profiles"]:
            for k in ("history", "reliability", "durability", "liveliness", "depth"):
                _as_int(q[k])
            for k in ("deadline", "lifespan", "liveliness_lease_duration"):
                _as_int(q[k]["sec"], unsigned=True), _as_int(q[k]["nsec"], unsigned=True)
            assert isinstance(q["avoid_ros_namespace_conventions"], bool)
        _as_int(t["message_count"], unsigned=True)
    assert all(isinstance(p, str) for p in node["relative_file_paths"])
    assert isinstance(node["compression_format"], str) and isinstance(node["compression_mode"], str)
    for f in node["files"]:
        assert isinstance(f["path"], str)
        _as_int(f["starting_time"]["nanoseconds_since_epoch"], unsigned=True)
        _as_int(f["duration"]["nanoseconds"], unsigned=True)
        _as_int(f["message_count"], unsigned=True)
    assert isinstance(node["custom_data"], dict)
    assert all(isinstance(k, str) and isinstance(v, str) for k, v in node["custom_data"].items())
    assert isinstance(node["ros_distro"], str)
    return node


@pytest.mark.parametrize("which", ["zero", "fixed"])
def test_rosbag2_record_has_every_key_rosbag2_decodes(files, which):
    s, meta = _summary(files[which])
    text = meta["rosbag2"]["serialized_metadata"]
    assert "&" not in text.split("custom_data:")[0]  # no YAML anchors/aliases
    node = decode_bag_metadata(yaml.safe_load(text))
    st = s.statistics
    assert node["starting_time"]["nanoseconds_since_epoch"] == st.message_start_time == (START if which == "fixed" else 0)
    assert node["duration"]["nanoseconds"] == st.message_end_time - st.message_start_time
    assert node["message_count"] == st.message_count == node["files"][0]["message_count"]
    assert node["storage_identifier"] == "mcap" and node["compression_mode"] == "" and node["ros_distro"] == "jazzy"
    by_topic = {t["topic_metadata"]["name"]: t for t in node["topics_with_message_count"]}
    for ch in s.channels.values():
        t = by_topic[ch.topic]
        assert t["message_count"] == st.channel_message_counts[ch.id]
        assert t["topic_metadata"]["type"] == s.schemas[ch.schema_id].name
        assert t["topic_metadata"]["type_description_hash"] == ch.metadata["topic_type_hash"]
        assert t["topic_metadata"]["offered_qos_profiles"] == yaml.safe_load(ch.metadata["offered_qos_profiles"])
    assert node["custom_data"] == meta["vss"]  # the vss keys mirrored
    assert meta["vss"]["start_time_ns"] == str(st.message_start_time)


def test_channel_metadata_is_what_humble_and_jazzy_read(files):
    """offered_qos_profiles with integer enums (rosbags parses them as rosbag2 does), the
    one-message topics transient local; topic_type_hash = Jazzy's RIHS01 of the type."""
    from rosbags.interfaces import QosDurability
    from rosbags.rosbag2.metadata import parse_qos
    from rosbags.typesys import Stores, get_typestore

    jazzy = get_typestore(Stores.ROS2_JAZZY)
    s, _ = _summary(files["zero"])
    for ch in s.channels.values():
        (qos,) = parse_qos(ch.metadata["offered_qos_profiles"])
        latched = ch.topic in ("/tf_static", "/vss/scene")
        assert qos.durability == (QosDurability.TRANSIENT_LOCAL if latched else QosDurability.VOLATILE), ch.topic
        assert ch.metadata["topic_type_hash"] == jazzy.hash_rihs01(s.schemas[ch.schema_id].name)


def test_rosbags_reads_the_file_as_a_rosbag2_bag(files, tmp_path):
    """The record as a bag directory's metadata.yaml (what `ros2 bag reindex` would write):
    rosbags' rosbag2 reader takes it, with the counts, distro and custom data."""
    from rosbags.rosbag2 import Reader

    _, meta = _summary(files["fixed"])
    node = yaml.safe_load(meta["rosbag2"]["serialized_metadata"])
    bag = tmp_path / "bag"
    bag.mkdir()
    shutil.copy(files["fixed"], bag / node["relative_file_paths"][0])
    (bag / "metadata.yaml").write_text(yaml.safe_dump({"rosbag2_bagfile_information": node}))
    with Reader(bag) as r:
        assert r.message_count == node["message_count"] and r.start_time == START
        assert r.ros_distro == "jazzy" and r.storage.metadata.custom == node["custom_data"]
        assert {c.topic: c.msgcount for c in r.connections} == {
            t["topic_metadata"]["name"]: t["message_count"] for t in node["topics_with_message_count"]}
        assert sum(1 for _ in r.messages()) == node["message_count"]


def test_fixed_start_time_offsets_every_stamp_and_reads_back_from_zero(braking, files):
    from rosbags.highlevel import AnyReader
    from rosbags.typesys import Stores, get_typestore

    assert bundle_mcap_bytes(braking.bundle, start_time_ns=START) == files["fixed"].read_bytes()  # still deterministic
    store = get_typestore(Stores.ROS2_JAZZY)
    ride_ns = np.round(braking.track.t * 1e9).astype(np.int64)
    with AnyReader([files["fixed"]]) as reader:
        conns = [c for c in reader.connections if c.topic == "/vss/pose"]
        stamps, logs = [], []
        for con, ts, raw in reader.messages(connections=conns):
            h = store.deserialize_cdr(raw, con.msgtype).header.stamp
            stamps.append(h.sec * 1_000_000_000 + h.nanosec)
            logs.append(ts)
    np.testing.assert_array_equal(stamps, START + ride_ns)
    np.testing.assert_array_equal(logs, START + ride_ns)
    back = read_bundle(files["fixed"])
    np.testing.assert_array_equal(back.track.t, read_bundle(files["zero"]).track.t)
    assert verify_mcap(files["fixed"])["ok"]


@pytest.mark.parametrize("bad", [-1, 2**31 * 1_000_000_000, 1.5, True])
def test_bad_start_times_are_refused(braking, bad):
    with pytest.raises(InputError, match="start time"):
        bundle_mcap_bytes(braking.bundle, start_time_ns=bad)


def _rewrite_like_rosbag2(src: Path, dst_dir: Path) -> Path:
    """Copy every message into a new bag with rosbags' rosbag2 writer (MCAP storage), as
    `ros2 bag convert` would: its own metadata and rosbag2 record, no `vss` metadata and no
    attachments. Returns the .mcap inside the bag directory."""
    from rosbags.highlevel import AnyReader
    from rosbags.rosbag2 import StoragePlugin, Writer
    from rosbags.typesys import Stores, get_typestore

    store = get_typestore(Stores.ROS2_JAZZY)
    with AnyReader([src]) as reader, Writer(dst_dir, version=9, storage_plugin=StoragePlugin.MCAP) as writer:
        out = {c.id: writer.add_connection(c.topic, c.msgtype, typestore=store) for c in reader.connections}
        for con, ts, raw in reader.messages():
            writer.write(out[con.id], ts, raw)
    (mcap,) = dst_dir.glob("*.mcap")
    return mcap


def test_a_file_rewritten_by_rosbag2_tools_verifies_with_the_rig(braking, files, tmp_path):
    from planner.rigs import load_rig

    stripped = _rewrite_like_rosbag2(files["fixed"], tmp_path / "bag")
    _, meta = _summary(stripped)
    assert "vss" not in meta
    with pytest.raises(InputError, match="--rig"):
        read_bundle(stripped)
    rig_doc = load_rig("williams2007").to_json_dict()
    back = read_bundle(stripped, rig_doc=rig_doc, limits=braking.bundle.limits)
    assert back.cable_names == braking.bundle.cable_names and back.track.rate_hz == braking.track.rate_hz
    np.testing.assert_array_equal(back.track.t, braking.track.t)
    np.testing.assert_array_equal(back.track.tensions, braking.track.tensions)
    rep = verify_mcap(stripped, rig_doc=rig_doc, limits=braking.bundle.limits)
    assert rep["ok"] and rep["checked_against"] == {"rig": "given", "limits": "given"}


def test_corrupt_files_say_what_is_wrong(files, tmp_path):
    data = files["zero"].read_bytes()
    cases = {"truncated": data[: len(data) // 3], "not_mcap": b"hello world" * 10, "empty": b"",
             "flipped": data[:5000] + bytes([data[5000] ^ 0xFF]) + data[5001:]}
    for name, blob in cases.items():
        p = tmp_path / f"{name}.mcap"
        p.write_bytes(blob)
        with pytest.raises(InputError) as e:
            read_bundle(p)
        msg = str(e.value)
        assert msg.split("unreadable or corrupt MCAP:")[-1].strip(), f"{name}: {msg!r}"
    with pytest.raises(InputError, match="directory"):
        read_bundle(tmp_path)


def test_the_rosbag2_yaml_is_the_same_with_or_without_libyaml(compiled_rides):
    """libyaml's emitter (when PyYAML has it) writes the text of the pure-Python one: the
    files' bytes do not depend on how PyYAML was built."""
    from planner.export.rosbag2 import _dump_yaml, bag_metadata
    from planner.export.track_file import _mcap_arguments

    for c in compiled_rides.values():
        meta = dict(_mcap_arguments(c.bundle, 0, 1)["metadata"])
        doc = yaml.safe_load(meta["rosbag2"]["serialized_metadata"])
        assert _dump_yaml(doc) == _dump_yaml(doc, pure=True) == meta["rosbag2"]["serialized_metadata"]
    odd = bag_metadata([], start_ns=0, end_ns=1, custom_data={"a": "é ü \u2603 'q' \"d\" \\ \t tab: {x} [y] #z\nline", "b": ""})
    assert _dump_yaml(odd) == _dump_yaml(odd, pure=True)
