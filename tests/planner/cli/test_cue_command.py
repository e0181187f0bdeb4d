"""`vss cue` as a user runs it."""

import json
import subprocess
import sys

import numpy as np

from planner.model.ride import load_ride


def vss(*args):
    return subprocess.run([sys.executable, "-m", "planner.cli", *args], capture_output=True, text=True, timeout=600)


def _csv(path, seconds=8.0, rate=100.0):
    from planner.cueing.vehicles import _pulse

    t = np.arange(int(seconds * rate) + 1) / rate
    rows = ["# a short braking run", "t_s,fx_m_s2,fy_m_s2,fz_m_s2,wx_rad_s,wy_rad_s,wz_rad_s"]
    fx = -3.0 * _pulse(t, 1.0, 6.0, 1.0)
    rows += [f"{1.7e9 + t[k]:.3f},{fx[k]:.6f},0,9.81,0,0,0" for k in range(t.size)]
    path.write_text("\n".join(rows) + "\n")
    return path


def test_cue_writes_a_ride_a_verified_track_a_scorecard_and_a_plot(tmp_path):
    tel = _csv(tmp_path / "run.csv")
    ride, track, card, png = tmp_path / "cue.yaml", tmp_path / "out" / "cue.mcap", tmp_path / "card.json", tmp_path / "cue.png"
    p = vss("cue", str(tel), "-o", str(ride), "--compile", str(track), "--scorecard", str(card), "--plot", str(png),
            "--output-rate", "200", "--json")
    assert p.returncode == 0, p.stderr
    s = json.loads(p.stdout)
    assert s["scale"] == 1.0 and s["track"] == str(track) and s["duration_s"] == 8.0
    r = load_ride(ride)  # the ride file is a valid ride: the neutral pose, then one sampled motion
    assert [type(k).__name__ for k in r.keyframes] == ["Keyframe", "SamplesMotion"] and len(r.keyframes[1].poses) == 801
    assert json.loads(card.read_text()) == s["scorecard"] and s["scorecard"]["specific_force"]["x"]["correlation"] > 0.1
    assert png.stat().st_size > 20_000
    p = vss("verify", str(track), "--json")
    assert p.returncode == 0 and json.loads(p.stdout)["ok"] is True
    p = vss("compile", str(ride), "-o", str(tmp_path / "again.mcap"), "--quiet")  # the ride compiles on its own
    assert p.returncode == 0, p.stderr


def test_cue_with_mpc(tmp_path):
    p = vss("cue", str(_csv(tmp_path / "run.csv")), "-o", str(tmp_path / "r.json"), "--method", "mpc", "--output-rate", "200", "--json")
    assert p.returncode == 0, p.stderr
    s = json.loads(p.stdout)
    assert s["scorecard"]["method"] == "mpc" and s["scorecard"]["mpc"]["failures"] == 0
    assert s["scorecard"]["specific_force"]["x"]["correlation"] > 0.9
    assert load_ride(tmp_path / "r.json").keyframes[1].motion == "samples"


def test_cue_errors_exit_2_with_one_line(tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text("t_s,fx_m_s2,fy_m_s2,fz_m_s2\n0,0,0,9.81\n")
    p = vss("cue", str(bad), "-o", str(tmp_path / "r.yaml"))
    assert p.returncode == 2 and "missing columns: the angular velocity" in p.stderr and "Traceback" not in p.stderr
    p = vss("cue", str(_csv(tmp_path / "ok.csv")), "-o", str(tmp_path / "r.yaml"), "--method", "lqr")
    assert p.returncode == 2 and "invalid choice: 'lqr'" in p.stderr
    p = vss("cue", str(tmp_path / "ok.csv"), "-o", str(tmp_path / "r.yaml"), "--topic", "/imu")
    assert p.returncode == 2 and "--topic" in p.stderr
    assert not (tmp_path / "r.yaml").exists()
