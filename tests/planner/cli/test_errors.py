"""The CLI's promise: exit 0 / 2 / 3 and no traceback for any user error, each error on a line
that says where (file:line for YAML) and what to do."""

import json
import subprocess
import sys

import pytest
import yaml

from tests.conftest import ride_doc


def vss(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "planner.cli", *map(str, args)], capture_output=True, text=True, timeout=300, cwd=cwd)


def no_traceback(p, code):
    assert p.returncode == code, (p.returncode, p.stdout, p.stderr)
    assert "Traceback" not in p.stderr and "Traceback" not in p.stdout
    return p


@pytest.fixture(scope="module")
def small(tmp_path_factory):
    """A short ride and its compiled track."""
    d = tmp_path_factory.mktemp("cli")
    ride = d / "small.yaml"
    ride.write_text(yaml.safe_dump(ride_doc()))
    track = d / "small.mcap"
    no_traceback(vss("compile", ride, "-o", track, "--quiet"), 0)
    return ride, track


def test_output_paths_that_cannot_be_written(small, tmp_path):
    ride, track = small
    (tmp_path / "afile").write_text("x")
    (tmp_path / "adir").mkdir()
    p = no_traceback(vss("compile", ride, "-o", tmp_path / "afile" / "t.mcap", "--quiet"), 2)
    assert "is a file, not a directory" in p.stderr
    p = no_traceback(vss("compile", ride, "-o", tmp_path / "adir", "--quiet"), 2)
    assert "is a directory" in p.stderr and "track.mcap" in p.stderr
    p = no_traceback(vss("compile", ride, "-o", tmp_path / "t.mcap", "--report", tmp_path / "adir", "--quiet"), 2)
    assert "--report" in p.stderr
    p = no_traceback(vss("plot", track, "-o", tmp_path / "afile", "--quiet"), 2)
    assert "not a directory" in p.stderr
    p = no_traceback(vss("workspace", "--grid", "3", "--plot", tmp_path / "adir"), 2)
    assert "--plot" in p.stderr
    # a missing directory is made
    no_traceback(vss("compile", ride, "-o", tmp_path / "new" / "sub" / "t.mcap", "--quiet"), 0)
    assert (tmp_path / "new" / "sub" / "t.mcap").is_file()


@pytest.mark.parametrize("blob, words", [(b"", "empty"), (b"not an mcap at all, no", "not an MCAP file"), (None, "truncated")])
def test_corrupt_mcap_says_what_is_wrong(small, tmp_path, blob, words):
    bad = tmp_path / "bad.mcap"
    bad.write_bytes(small[1].read_bytes()[:5000] if blob is None else blob)
    p = no_traceback(vss("verify", bad), 2)
    assert words in p.stderr and not p.stderr.rstrip().endswith(":")


def test_verify_names_missing_files_and_directories(tmp_path):
    assert "no file" in no_traceback(vss("verify", tmp_path / "nope.mcap"), 2).stderr
    assert "is a directory" in no_traceback(vss("verify", tmp_path), 2).stderr
    assert "--limits needs --rig" in no_traceback(vss("verify", tmp_path / "x.mcap", "--limits", "l.yaml"), 2).stderr


def test_ik_out_of_range_is_exit_3_with_the_cables_named():
    p = no_traceback(vss("ik", "--pose", "0", "0", "9", "0", "0", "0"), 3)
    assert "out of the length range" in p.stderr and "cable_7 8.8189 m" in p.stderr and "NO: > 4.5 m" in p.stdout
    p = no_traceback(vss("ik", "--pose", "0", "0", "9", "0", "0", "0", "--json"), 3)
    out = json.loads(p.stdout)
    assert out["in_range"] is False and {b["cable"] for b in out["out_of_range"]} == {f"cable_{i}" for i in range(1, 10)}
    assert out["out_of_range"][0]["limit"] == "length_max_m" and len(out["lengths_m"]) == 9
    assert json.loads(no_traceback(vss("ik", "--pose", "0", "0", "1.5", "0", "0", "0", "--json"), 0).stdout)["in_range"] is True


def test_every_validation_error_with_its_line_and_a_suggestion(tmp_path):
    ride = tmp_path / "typos.yaml"
    ride.write_text("format: vss-ride/1\nname: typos\nplaning:\n  tension_margin_N: 3\nkeyframes:\n"
                    "  - pose: [0, 0, 1.5, 0, 0, 0]\n    hodl: 1.0\n  - pose: [0, 0]\n")
    p = no_traceback(vss("compile", ride, "-o", tmp_path / "t.mcap"), 2)
    lines = p.stderr.strip().splitlines()
    assert lines[0] == "vss: error: 3 errors:"
    assert f"{ride}:3:1: planing: Extra inputs are not permitted (did you mean 'planning'?)" in lines[1]
    assert f"{ride}:7:5: keyframes[0].hodl: Extra inputs are not permitted (did you mean 'hold'?)" in lines[2]
    assert f"{ride}:8:5: keyframes[1].pose:" in lines[3] and "at least 6" in lines[3]
    p = no_traceback(vss("compile", ride, "-o", tmp_path / "t.mcap", "--json"), 2)
    errs = json.loads(p.stdout)["errors"]
    assert [(e["line"], e["column"], e["file"]) for e in errs] == [(3, 1, str(ride)), (7, 5, str(ride)), (8, 5, str(ride))]


def test_unknown_keys_far_from_any_name_list_the_allowed_ones(tmp_path):
    ride = tmp_path / "far.yaml"
    ride.write_text(yaml.safe_dump(ride_doc(transitions={"zzzz": True})))
    p = no_traceback(vss("compile", ride, "-o", tmp_path / "t.mcap"), 2)
    assert "transitions.zzzz" in p.stderr and "keys here: from_home, to_home" in p.stderr


def test_yaml_errors_name_the_file_and_line(tmp_path):
    ride = tmp_path / "broken.yaml"
    ride.write_text("format: vss-ride/1\nname: x\nkeyframes: [\n  {pose: [0, 0, 1.5, 0, 0, 0]\n")
    p = no_traceback(vss("compile", ride, "-o", tmp_path / "t.mcap"), 2)
    assert f"{ride}:" in p.stderr and "<unicode string>" not in p.stderr and "not valid YAML" in p.stderr
    rig = tmp_path / "rig.yaml"
    rig.write_text("name: [x\n")
    p = no_traceback(vss("ik", "--pose", "0", "0", "1.5", "0", "0", "0", "--rig", rig), 2)
    assert f"{rig}:2:1: not valid YAML" in p.stderr
    binary = tmp_path / "bin.yaml"
    binary.write_bytes(b"\xff\xfe\x00garbage")
    assert "not UTF-8" in no_traceback(vss("compile", binary, "-o", tmp_path / "t.mcap"), 2).stderr


def test_start_time_options(small, tmp_path):
    ride, _ = small
    a, b = tmp_path / "a.mcap", tmp_path / "b.mcap"
    no_traceback(vss("compile", ride, "-o", a, "--quiet", "--start-time", "2026-01-01T00:00:00Z"), 0)
    no_traceback(vss("compile", ride, "-o", b, "--quiet", "--start-time", "1767225600"), 0)
    assert a.read_bytes() == b.read_bytes()
    assert "time zone" in no_traceback(vss("compile", ride, "-o", a, "--start-time", "2026-01-01T00:00:00"), 2).stderr
    assert "nanoseconds" in no_traceback(vss("compile", ride, "-o", a, "--start-time", "1.0000000001"), 2).stderr
    assert "from 1970" in no_traceback(vss("compile", ride, "-o", a, "--start-time", "-5"), 2).stderr
    assert json.loads(no_traceback(vss("verify", a, "--json"), 0).stdout)["ok"]


def test_verify_a_track_rosbag2_tools_rewrote(small, tmp_path):
    """rosbag2 tools drop the vss metadata and attachments: verify names --rig, and passes with it."""
    from tests.planner.export.test_rosbag2 import _rewrite_like_rosbag2

    stripped = _rewrite_like_rosbag2(small[1], tmp_path / "bag")
    p = no_traceback(vss("verify", stripped), 2)
    assert "--rig" in p.stderr
    limits = tmp_path / "limits.yaml"
    limits.write_text("limits:\n  tension_min_N: 20.0\n")
    p = no_traceback(vss("verify", stripped, "--rig", "williams2007", "--limits", limits, "--json"), 0)
    rep = json.loads(p.stdout)
    assert rep["ok"] and rep["checked_against"] == {"rig": "given", "limits": "given"}
    limits.write_text("cable_speed_max: 3\n")
    p = no_traceback(vss("verify", stripped, "--rig", "williams2007", "--limits", limits), 2)
    assert "did you mean 'cable_speed_max_m_s'?" in p.stderr
    limits.write_text("cable_speed_max_m_s: 0.001\n")  # tighter than the track: it fails, exit 3
    no_traceback(vss("verify", stripped, "--rig", "williams2007", "--limits", limits), 3)


def test_piped_output_is_not_wrapped(small):
    """Not a terminal: each verification check is one line however long (rich wrapped at 80)."""
    p = no_traceback(vss("verify", small[1]), 0)
    checks = json.loads(vss("verify", small[1], "--json").stdout)["checks"]
    lines = p.stdout.splitlines()
    assert len(lines) == len(checks) + 1 and lines[-1] == "verified"
    assert max(map(len, lines)) > 120


@pytest.mark.parametrize("text, ns", [("1767225600", 1767225600 * 10**9), ("1.000000001", 1_000_000_001),
                                      ("2026-01-01T00:00:00Z", 1767225600 * 10**9), ("2026-01-01T01:00:00+01:00", 1767225600 * 10**9)])
def test_start_time_parsing(text, ns):
    from planner.cli.common import start_time_ns

    assert start_time_ns(text) == ns


@pytest.mark.parametrize("text, words", [("-5", "from 1970"), ("1e400", "2038"), ("nan", "not a time"), ("x", "ISO 8601"),
                                         ("1.0000000001", "nine decimals"), ("2026-01-01T00:00:00", "time zone")])
def test_bad_start_times(text, words):
    from planner.base.errors import InputError
    from planner.cli.common import start_time_ns

    with pytest.raises(InputError, match=words):
        start_time_ns(text)
