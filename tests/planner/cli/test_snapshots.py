"""The CLI as a user runs it: a real subprocess, JSON on stdout, exit codes."""

import json
import subprocess
import sys

import numpy as np
import pytest


def vss(*args, check=True):
    p = subprocess.run([sys.executable, "-m", "planner.cli", *args], capture_output=True, text=True, timeout=120)
    if check and p.returncode != 0:
        raise AssertionError(f"vss {' '.join(args)} → {p.returncode}\n{p.stdout}\n{p.stderr}")
    return p


def test_ik_json(paper_cases):
    out = json.loads(vss("ik", "--pose", "0.2", "0.6", "1.5", "15", "10", "5", "--json").stdout)
    np.testing.assert_allclose(out["lengths_m"], paper_cases["snapshot_5_1"]["lengths_m"], atol=5e-5)
    for k, v in paper_cases["snapshot_5_1"]["platform_points_m"].items():
        np.testing.assert_allclose(out["platform_points_m"][k], v, atol=5e-5)


def test_fk_json(paper_cases):
    L = [str(x) for x in paper_cases["snapshot_5_1"]["lengths_m"]]
    out = json.loads(vss("fk", "--lengths", *L, "--json").stdout)
    assert out["pose"]["alpha_deg"] == pytest.approx(15, abs=0.01)
    assert out["pose"]["x"] == pytest.approx(0.2, abs=1e-4)
    assert np.array(out["T"]).shape == (4, 4) and out["residual_m"] < 1e-4


@pytest.mark.parametrize("method, feasible", [("particular", False), ("nnls", False), ("lower", True), ("qp", True)])
def test_tensions_json(method, feasible, paper_cases):
    args = ["tensions", "--pose", "0.2", "0.6", "1.5", "15", "10", "5", "--method", method, "--json"]
    if method == "lower":
        args += ["--lower", "50", "50", "50"]
    out = json.loads(vss(*args).stdout)
    assert out["method"] == method and out["feasible"] is feasible and len(out["tensions_N"]) == 9
    if method == "lower":
        np.testing.assert_allclose(out["tensions_N"], paper_cases["snapshot_5_1"]["tensions_lower_specified_50N"], atol=0.006)
    if method == "particular":
        np.testing.assert_allclose(out["tensions_N"], paper_cases["snapshot_5_1"]["tensions_particular_N"], atol=0.011)


def test_bad_input_exits_2():
    p = vss("fk", "--lengths", "1", "2", "3", "--json", check=False)
    assert p.returncode == 2 and "9 finite cable lengths" in p.stderr
    p = vss("ik", "--pose", "0", "0", "1.5", "0", "0", "0", "--rig", "missing.yaml", check=False)
    assert p.returncode == 2 and "no built-in rig" in p.stderr
    p = vss("fk", "--lengths", *["9"] * 9, check=False)
    assert p.returncode == 2 and "residual" in p.stderr


def test_human_output_and_schema():
    assert "cable_9" in vss("ik", "--pose", "0", "0", "1.5", "0", "0", "0").stdout
    s = json.loads(vss("schema", "rig").stdout)
    assert s["title"] == "RigFile"
