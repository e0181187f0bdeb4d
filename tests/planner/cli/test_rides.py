"""`vss compile | verify | plot` as a user runs them."""

import json
import subprocess
import sys

from tests.conftest import ROOT, ride_doc


def vss(*args):
    return subprocess.run([sys.executable, "-m", "planner.cli", *args], capture_output=True, text=True, timeout=300)


def test_compile_verify_plot(tmp_path):
    out, rep = tmp_path / "o.mcap", tmp_path / "r.json"
    p = vss("compile", str(ROOT / "rides" / "car_chicane.yaml"), "-o", str(out), "--report", str(rep), "--json")
    assert p.returncode == 0, p.stderr
    s = json.loads(p.stdout)
    assert s["verification"]["ok"] and out.is_file() and json.loads(rep.read_text())["verification"]["ok"]
    p = vss("verify", str(out), "--json")
    assert p.returncode == 0 and json.loads(p.stdout)["ok"] is True
    p = vss("plot", str(out), "-o", str(tmp_path / "plots"), "--json")
    files = json.loads(p.stdout)["files"]
    names = {f.rsplit("/", 1)[-1] for f in files}
    assert {"7a_pose.png", "7b_lengths.png", "7c_tensions_particular.png", "7d_tensions_nnls.png", "7e_tensions_lower.png",
            "speeds.png", "accelerations.png", "tension_margins.png"} <= names
    assert all((tmp_path / "plots" / n).stat().st_size > 10_000 for n in names)


def test_compile_in_processes_or_threads_writes_the_same_bytes(tmp_path):
    """`--parallel processes` (the default: forked workers) and `--parallel threads`."""
    src = str(ROOT / "rides" / "roller_coaster_crest.yaml")
    outs = [tmp_path / f"{how}.mcap" for how in ("processes", "threads")]
    for out in outs:
        p = vss("compile", src, "-o", str(out), "--parallel", out.stem, "--quiet")
        assert p.returncode == 0, p.stderr
    assert outs[0].read_bytes() == outs[1].read_bytes()
    p = vss("compile", src, "-o", str(outs[0]), "--parallel", "fork")
    assert p.returncode == 2 and "invalid choice: 'fork'" in p.stderr


def test_infeasible_ride_writes_no_mcap_and_a_report(tmp_path):
    """(Its authored segment's check fails in a forked worker, then again in the process,
    which names it.)"""
    import yaml

    ride = tmp_path / "bad.yaml"
    ride.write_text(yaml.safe_dump(ride_doc(keyframes=[{"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": [0.4, 0.1, 1.7, 10, 5, 0], "t": 0.2}])))
    out, rep = tmp_path / "o.mcap", tmp_path / "r.json"
    p = vss("compile", str(ride), "-o", str(out), "--report", str(rep), "--quiet")
    assert p.returncode == 3 and not out.exists()
    r = json.loads(rep.read_text())["report"]
    assert r["min_feasible_duration_s"] > 0.2 and r["segment"] == 0 and r["keyframe"] == 1
    assert "at least" in p.stderr


def test_bad_ride_file_exit_2(tmp_path):
    ride = tmp_path / "bad.yaml"
    ride.write_text("format: vss-ride/1\nname: x\nkeyframes:\n  - pose: [0, 0]\n")
    p = vss("compile", str(ride), "-o", str(tmp_path / "o.mcap"))
    assert p.returncode == 2 and "keyframes[0].pose" in p.stderr and "Traceback" not in p.stderr


def test_tampered_file_fails_verify(tmp_path):
    out = tmp_path / "o.mcap"
    assert vss("compile", str(ROOT / "rides" / "car_braking.yaml"), "-o", str(out), "--quiet").returncode == 0
    data = bytearray(out.read_bytes())
    data[len(data) // 2] ^= 0xFF
    bad = tmp_path / "bad.mcap"
    bad.write_bytes(bytes(data))
    p = vss("verify", str(bad))
    assert p.returncode in (2, 3) and "Traceback" not in p.stderr


def test_threads_option_gives_the_same_file(tmp_path):
    """Long enough (24 s at 1 kHz) for the per-sample steps to split too; VSS_THREADS is read
    when --threads is not given, and a bad one is a clear error."""
    import os

    import yaml

    ride = tmp_path / "long.yaml"
    ride.write_text(yaml.safe_dump(ride_doc(output_rate_hz=1000, keyframes=[
        {"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": [0.2, 0.1, 1.6, 5, 3, 0], "hold": 12.0},
        {"pose": [0.0, -0.1, 1.5, 0, 2, 4], "hold": 10.0}])))
    files = [tmp_path / f"{n}.mcap" for n in (1, 2)]
    for n, f in zip((1, 2), files):
        p = subprocess.run([sys.executable, "-m", "planner.cli", "compile", str(ride), "-o", str(f), "--quiet"],
                           capture_output=True, text=True, timeout=300, env={**os.environ, "VSS_THREADS": str(n)})
        assert p.returncode == 0, p.stderr
    assert files[0].read_bytes() == files[1].read_bytes()
    p = subprocess.run([sys.executable, "-m", "planner.cli", "compile", str(ride), "-o", str(tmp_path / "x.mcap"), "--quiet"],
                       capture_output=True, text=True, timeout=300, env={**os.environ, "VSS_THREADS": "two"})
    assert p.returncode == 2 and "VSS_THREADS" in p.stderr and "Traceback" not in p.stderr
    assert vss("compile", str(ride), "-o", str(tmp_path / "y.mcap"), "--quiet", "--threads", "2").returncode == 0
    assert (tmp_path / "y.mcap").read_bytes() == files[0].read_bytes()


def test_compile_with_a_cache_directory_replans_nothing_unchanged_and_writes_the_same_bytes(tmp_path):
    """`vss compile --cache DIR`: a second compile of the ride (a new process) takes every
    planned segment from DIR, and the file is byte for byte the one without a cache."""
    src = ROOT / "rides" / "ptp_tour.yaml"
    plain, first, second = tmp_path / "plain.mcap", tmp_path / "first.mcap", tmp_path / "second.mcap"
    assert vss("compile", str(src), "-o", str(plain), "--quiet").returncode == 0
    runs = []
    for out in (first, second):
        p = vss("compile", str(src), "-o", str(out), "--cache", str(tmp_path / "cache"), "--json")
        assert p.returncode == 0, p.stderr
        runs.append(json.loads(p.stdout))
    planned = sum(s["kind"] in ("move", "ptp") for s in runs[0]["segments"])
    assert planned > 0 and runs[1]["cache"]["hits"] >= planned + runs[0]["cache"]["hits"]
    assert plain.read_bytes() == first.read_bytes() == second.read_bytes()
    assert list((tmp_path / "cache").glob("??/*.pkl"))
