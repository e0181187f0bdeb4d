"""`vss compile RIDE... -o OUTDIR/`: a batch in parallel processes, as a user runs it."""

import hashlib
import json
import subprocess
import sys

import yaml

from tests.conftest import ROOT, ride_doc

GOLDEN = json.loads((ROOT / "tests" / "data" / "golden_tracks.json").read_text())["sha256"]


def vss(*args):
    return subprocess.run([sys.executable, "-m", "planner.cli", *args], capture_output=True, text=True, timeout=600)


def _sha(path):
    return hashlib.sha256(path.read_bytes()).hexdigest()


def test_batch_writes_each_ride_beside_the_others_names_failures_and_exits_nonzero(tmp_path):
    bad = tmp_path / "typo.yaml"
    bad.write_text(yaml.safe_dump(ride_doc(keyframes=[{"pose": [0, 0, 1.5, 0, 0, 0], "hodl": 1}])))
    fast = tmp_path / "too_fast.yaml"
    fast.write_text(yaml.safe_dump(ride_doc(keyframes=[{"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": [0.4, 0.1, 1.7, 10, 5, 0], "t": 0.2}])))
    good = [ROOT / "rides" / "car_braking.yaml", ROOT / "rides" / "sailboat_swell.yaml"]
    out, reports = tmp_path / "out", tmp_path / "reports"
    p = vss("compile", str(good[0]), str(bad), str(fast), str(good[1]), "-o", f"{out}/", "--report", str(reports), "--jobs", "2")
    assert p.returncode == 3, p.stderr  # the largest code of the failures (2 bad input, 3 infeasible)
    # each good ride in its own file, the same bytes as a single compile (the golden tracks)
    for r in good:
        assert _sha(out / f"{r.stem}.mcap") == GOLDEN[r.stem]
        assert f"verified {yaml.safe_load(r.read_text())['name']}:" in p.stdout
        assert json.loads((reports / f"{r.stem}.json").read_text())["verification"]["ok"]
    assert not (out / "typo.mcap").exists() and not (out / "too_fast.mcap").exists()
    assert f"vss: error: {bad}:" in p.stderr and "hodl" in p.stderr
    assert f"vss: error: {fast}:" in p.stderr and "at least" in p.stderr
    assert json.loads((reports / "too_fast.json").read_text())["report"]["segment"] == 0
    summary = p.stderr.strip().splitlines()[-1]
    assert summary.startswith("compiled 2 of 4 rides in ") and "2 failed: typo.yaml, too_fast.yaml" in summary


def test_batch_json_and_success(tmp_path):
    rides = [ROOT / "rides" / "car_braking.yaml"]
    p = vss("compile", *map(str, rides), "-o", f"{tmp_path}/", "--json", "--jobs", "1", "--threads", "1")  # one ride, a directory
    assert p.returncode == 0, p.stderr
    doc = json.loads(p.stdout)
    assert doc["ok"] and doc["jobs"] == 1 and doc["threads"] == 1
    (r,) = doc["rides"]
    assert r["ok"] and r["exit_code"] == 0 and r["summary"]["verification"]["ok"] and r["output"] == str(tmp_path / "car_braking.mcap")
    assert _sha(tmp_path / "car_braking.mcap") == GOLDEN["car_braking"]


def test_batch_refuses_two_rides_with_one_stem_before_any_work(tmp_path):
    (tmp_path / "a").mkdir()
    twin = tmp_path / "a" / "car_braking.yaml"
    twin.write_text((ROOT / "rides" / "car_braking.yaml").read_text())
    p = vss("compile", str(ROOT / "rides" / "car_braking.yaml"), str(twin), "-o", str(tmp_path / "out") + "/")
    assert p.returncode == 2 and "would both write" in p.stderr and "car_braking.mcap" in p.stderr
    assert not (tmp_path / "out").exists()
    p = vss("compile", str(twin), str(twin.with_name("x.yaml")), "-o", str(twin))
    assert p.returncode == 2 and "not a directory" in p.stderr
