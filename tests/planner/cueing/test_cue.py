"""Cued rides: verified whatever the telemetry asks, deterministic, with the cue in the track
file; the sample runs' scorecards pinned (tests/data/cue_scorecards.json)."""

import hashlib
import json

import numpy as np
import pytest

from planner.cueing import CueOptions, Telemetry, cue_ride
from tests.conftest import ROOT

PINNED = ROOT / "tests" / "data" / "cue_scorecards.json"


def _harsh(seconds=12.0):
    """Square waves of 14 m/s², 4 m/s² heave and 1.2 rad/s yaw: far beyond any rig."""
    t = np.arange(0, seconds, 0.01)
    on = (t > 1) & (t < seconds - 1)
    sq = np.sign(np.sin(2 * np.pi * 0.8 * t)) * on
    f = np.c_[14 * sq, -10 * sq, 9.81 + 4 * np.sign(np.sin(2 * np.pi * 1.7 * t)) * on]
    return Telemetry(t=t + 1e9, specific_force=f, angular_velocity=np.c_[0.8 * sq, 0.5 * sq, 1.2 * sq], source="harsh")


def _mild(seconds=10.0):
    """Sustained, slowly applied forces (what tilt coordination delivers) and a little yaw, 200 Hz."""
    from planner.cueing.vehicles import _pulse

    t = np.arange(0, seconds, 0.005)
    f = np.c_[1.2 * _pulse(t, 1.0, 9.0, 3.0), -0.8 * _pulse(t, 2.0, 8.0, 2.5), 9.81 + 0.2 * np.sin(6 * t) * _pulse(t, 1, 9, 1)]
    w = np.c_[0.0 * t, 0.0 * t, 0.2 * _pulse(t, 3.0, 6.0, 1.0)]
    return Telemetry(t=t, specific_force=f, angular_velocity=w, source="mild")


@pytest.mark.parametrize("method", ["washout", "mpc"])
def test_a_vehicle_at_rest_is_cued_and_verifies(method):
    """Constant telemetry (a parked vehicle, 21 s at 200 Hz): the MPC drifts 1 mm in heave, and
    with its poses written to 1e-7 m the spline through them failed the verifier's acceleration
    consistency at 100 Hz (1.12e-3 against 1.01e-3 m/s²), a planner defect the cue did not
    catch; written to 1e-9 m it verifies (found by random telemetry)."""
    res = cue_ride(_parked(), name="parked", options=CueOptions(method=method, output_rate_hz=100.0))
    assert res.compiled.bundle.verified and res.scale == 1.0


def test_samples_the_output_rate_cannot_resolve_are_the_motions_not_a_planner_defect(monkeypatch):
    """The same cue written as before (1e-7 m, 1e-6°): compile_ride refuses the motion as
    authored (InfeasibleError naming it and the check), not as a planner defect, so the cue
    scales it down like any infeasible motion until it verifies."""
    from planner.cueing import cue

    monkeypatch.setattr(cue, "DECIMALS_M", 7)
    monkeypatch.setattr(cue, "DECIMALS_DEG", 6)
    res = cue_ride(_parked(), name="parked", options=CueOptions(method="mpc", output_rate_hz=100.0))
    first = res.tries[0]
    assert not first["ok"] and first["check"] == "acceleration_consistency"
    assert first["message"].startswith("segment 0 (the motion, keyframes[1]): the spline through its samples varies faster than 100 Hz")
    assert res.compiled.bundle.verified and 0 < res.scale < 1


def _parked() -> Telemetry:
    """A parked vehicle: 21 s of constant telemetry at 200 Hz (found as random telemetry)."""
    t = 97.62437057077041 + np.arange(4189) / 200.0
    return Telemetry(t=t, specific_force=np.tile([0.0, 0.0, 9.80665], (t.size, 1)), angular_velocity=np.zeros((t.size, 3)), source="parked")


def test_a_run_far_beyond_the_rig_is_scaled_down_until_it_verifies():
    res = cue_ride(_harsh(), name="harsh", options=CueOptions(output_rate_hz=200))
    assert res.compiled.bundle.verified
    assert len(res.tries) >= 2 and not res.tries[0]["ok"] and res.tries[-1]["ok"]
    assert 0 < res.scale < 1 and res.scorecard["scale"] == res.scale
    assert res.compiled.duration == pytest.approx(_harsh().duration)  # cue time is vehicle time: nothing stretched
    assert [s.stretch for s in res.compiled.segments] == [1.0] * len(res.compiled.segments)


def test_cueing_is_deterministic_and_the_track_carries_the_cue(tmp_path):
    from rosbags.highlevel import AnyReader
    from rosbags.typesys import Stores, get_typestore

    from planner.export import bundle_mcap_bytes, write_bundle

    opts = CueOptions(output_rate_hz=200)
    a, b = cue_ride(_mild(), name="mild", options=opts), cue_ride(_mild(), name="mild", options=opts)
    assert a.ride == b.ride and a.scale == b.scale == 1.0
    data = bundle_mcap_bytes(a.compiled.bundle)
    assert hashlib.sha256(data).digest() == hashlib.sha256(bundle_mcap_bytes(b.compiled.bundle)).digest()
    summary = a.compiled.summary()
    assert summary["cue"] == a.scorecard and summary["verification"]["ok"]
    path = write_bundle(a.compiled.bundle, tmp_path / "cue.mcap")
    jazzy = get_typestore(Stores.ROS2_JAZZY)
    got = {}
    with AnyReader([path]) as reader:
        cons = [c for c in reader.connections if c.topic.startswith("/vss/cue/")]
        assert {(c.topic, c.msgtype) for c in cons} == {("/vss/cue/vehicle", "sensor_msgs/msg/Imu"), ("/vss/cue/rider", "sensor_msgs/msg/Imu")}
        for con, _, raw in reader.messages(connections=cons):
            m = jazzy.deserialize_cdr(raw, con.msgtype)
            got.setdefault(con.topic, []).append([m.linear_acceleration.x, m.linear_acceleration.y, m.linear_acceleration.z,
                                                  m.angular_velocity.z, m.orientation_covariance[0]])
        last = {con.topic: jazzy.deserialize_cdr(raw, con.msgtype) for con, _, raw in reader.messages(connections=cons)}
    layout = json.loads((ROOT / "docs" / "foxglove" / "vss-cue-layout.json").read_text())
    paths = [p["value"] for k, v in layout["configById"].items() if k.startswith("Plot!") for p in v["paths"]]
    assert len(paths) == 12
    for plotted in paths:  # every plotted path is a field of the cued track's messages
        topic, *fields = plotted.split(".")
        value = last[topic]
        for f in fields:
            value = getattr(value, f)
        assert isinstance(value, float), plotted
    veh, rid = np.array(got["/vss/cue/vehicle"]), np.array(got["/vss/cue/rider"])
    assert len(veh) == len(rid) == a.compiled.track.n_samples
    np.testing.assert_allclose(veh[:, :3], a.compiled.bundle.cue.vehicle_f)
    np.testing.assert_allclose(rid[:, :3], a.compiled.bundle.cue.rider_f)
    assert (veh[:, 4] == -1).all() and (rid[:, 4] == 0).all()  # the vehicle's orientation is unknown, the rider's known
    from mcap.reader import make_reader

    with path.open("rb") as f:
        meta = {m.name: m.metadata for m in make_reader(f).iter_metadata()}
    assert json.loads(meta["vss_cue"]["scorecard"]) == json.loads(json.dumps(a.scorecard))
    assert meta["vss_cue"]["method"] == "washout"


def test_the_rider_follows_a_gentle_cue_closely():
    res = cue_ride(_mild(), name="mild", options=CueOptions(output_rate_hz=200))
    sf = res.scorecard["specific_force"]
    for ax in "xy":  # (tilt coordination: rate-limited and low-passed, so late by most of a second)
        assert sf[ax]["correlation"] > 0.8 and sf[ax]["rmse"] < 0.3 and 0.3 < sf[ax]["delay_s"] < 1.0
        assert sf[ax]["false_cues"]["seconds"] < 0.2
    ws = res.scorecard["workspace"]
    assert 0 < ws["volume_fraction"] < 0.01 and all(0 < v < 0.2 for v in ws["length_range_fraction"].values())


#: Tolerances of the pinned scorecards: absolute, per figure [its unit].
TOL = {"rmse": 0.02, "correlation": 0.02, "delay_s": 0.05, "seconds": 0.2, "count": 2, "rider": 0.05, "scale": 0.02}


def _flat(card: dict) -> dict:
    out = {"scale": card["scale"]}
    for sig in ("specific_force", "angular_velocity"):
        for ax, s in card[sig].items():
            out |= {f"{sig}.{ax}.{k}": s[k] for k in ("rmse", "correlation", "delay_s")}
            out |= {f"{sig}.{ax}.false_cues.{k}": v for k, v in s["false_cues"].items()}
            if "msdv_m_s15" in s:
                out[f"{sig}.{ax}.msdv_m_s15.rider"] = s["msdv_m_s15"]["rider"]
    return out


def sample_cues():
    from planner.cueing import telemetry_from_csv, telemetry_from_mcap

    tel = ROOT / "rides" / "telemetry"
    return {"car_lap": telemetry_from_csv(tel / "car_lap.csv"), "aircraft": telemetry_from_mcap(tel / "aircraft.mcap")}


RUNS = [("car_lap", "washout"), ("aircraft", "washout"), ("car_lap", "mpc"), ("aircraft", "mpc")]


def _key(name, method):
    return name if method == "washout" else f"{name}_{method}"


@pytest.mark.slow
@pytest.mark.parametrize("name, method", RUNS)
def test_sample_runs_verify_and_keep_their_scorecards(name, method):
    res = cue_ride(sample_cues()[name], name=name, options=CueOptions(method=method))
    assert res.compiled.bundle.verified
    got, want = _flat(res.scorecard), _flat(json.loads(PINNED.read_text())[_key(name, method)])
    assert got.keys() == want.keys()
    for k, v in want.items():
        if v is None or got[k] is None:
            assert v == got[k], k
            continue
        assert abs(got[k] - v) <= TOL[k.rsplit(".", 1)[-1]], f"{name} {method} {k}: {got[k]} (pinned {v})"


@pytest.mark.parametrize("name", ["car_lap", "aircraft"])
def test_mpc_has_the_lower_specific_force_error_on_the_sample_runs(name):
    """On the pinned scorecards (which the slow test holds to fresh runs): the MPC's specific-force
    RMSE is lower than the washout's on every axis (on x, the braking and launching, by 30 % at least)."""
    pinned = json.loads(PINNED.read_text())
    w, m = pinned[name]["specific_force"], pinned[f"{name}_mpc"]["specific_force"]
    for ax in "xyz":
        assert m[ax]["rmse"] < (0.7 if ax == "x" else 0.95) * w[ax]["rmse"], ax
    assert pinned[f"{name}_mpc"]["mpc"]["failures"] == 0


def record() -> None:
    """Pin the sample runs' scorecards anew: `python -m tests.planner.cueing.test_cue`."""
    tels = sample_cues()
    doc = {_key(name, method): cue_ride(tels[name], name=name, options=CueOptions(method=method)).scorecard for name, method in RUNS}
    for card in doc.values():  # (solve times are the machine's: not pinned)
        card.get("mpc", {}).update({k: None for k in ("solve_s_median", "solve_s_p99", "solve_s_max", "realtime")})
    PINNED.write_text(json.dumps(doc, indent=1, sort_keys=True) + "\n")
    print(f"wrote {PINNED.relative_to(ROOT)}")


if __name__ == "__main__":
    record()
