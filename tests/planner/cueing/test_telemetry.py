"""Telemetry in: the documented CSV and MCAP (sensor_msgs/Imu, nav_msgs/Odometry), with errors
that name the line, the column and the units."""

import io

import numpy as np
import pytest

from planner.base.errors import InputError
from planner.cueing.telemetry import Telemetry, telemetry_from_csv
from planner.cueing.telemetry_mcap import telemetry_from_mcap
from planner.cueing.vehicles import aircraft, car_lap, telemetry_csv, telemetry_mcap_bytes
from tests.conftest import ROOT

TELEMETRY = ROOT / "rides" / "telemetry"
HEADER = "t_s,fx_m_s2,fy_m_s2,fz_m_s2,wx_rad_s,wy_rad_s,wz_rad_s"


def _csv(tmp_path, header=HEADER, rows=None, n=200, rate=100.0, start=1.7e9, text=None):
    if text is None:
        rows = rows if rows is not None else [f"{start + k / rate:.3f},0.1,0,9.81,0,0,0.01" for k in range(n)]
        text = header + "\n" + "\n".join(rows) + "\n"
    p = tmp_path / "tel.csv"
    p.write_text(text)
    return p


def test_the_sample_files_are_what_the_vehicle_models_make():
    assert (TELEMETRY / "car_lap.csv").read_text() == telemetry_csv(car_lap())
    assert (TELEMETRY / "aircraft.mcap").read_bytes() == telemetry_mcap_bytes(aircraft())


def test_csv_from_a_wall_clock_starts_at_zero():
    tel = telemetry_from_csv(TELEMETRY / "car_lap.csv")
    assert tel.t[0] == 0.0 and tel.duration == pytest.approx(46.0) and tel.rate_hz == pytest.approx(100.0)
    ref = car_lap()
    np.testing.assert_allclose(tel.specific_force, ref.specific_force, atol=1e-6)
    np.testing.assert_allclose(tel.attitude, ref.attitude, atol=1e-6)


def test_csv_units_and_acceleration_columns(tmp_path):
    rows = [f"{k * 10},0.1,0,1.0,5.7,0,0" for k in range(100)]  # t in ms, force in g, rates in deg/s
    tel = telemetry_from_csv(_csv(tmp_path, header="t_ms,fx_g,fy_g,fz_g,wx_deg_s,wy_deg_s,wz_deg_s", rows=rows))
    assert tel.rate_hz == pytest.approx(100.0)
    np.testing.assert_allclose(tel.specific_force[0], [0.980665, 0, 9.80665])
    assert tel.angular_velocity[0, 0] == pytest.approx(np.deg2rad(5.7))
    rows = [f"{k / 50},1.0,0,0,0,0,0,0,0.1,0" for k in range(100)]  # acceleration, pitched 0.1 rad nose up
    tel = telemetry_from_csv(_csv(tmp_path, header="t_s,ax_m_s2,ay_m_s2,az_m_s2,wx_rad_s,wy_rad_s,wz_rad_s,roll_rad,pitch_rad,yaw_rad",
                                  rows=rows))
    np.testing.assert_allclose(tel.specific_force[0], [1.0 - 9.81 * np.sin(0.1), 0, 9.81 * np.cos(0.1)], atol=1e-12)


@pytest.mark.parametrize("case, words", [
    ("no-time", "no time column: name it t_s"),
    ("no-omega", "missing columns: the angular velocity wx_rad_s"),
    ("partial", "needs all three columns: missing fz_m_s2"),
    ("backwards", "line 4: time 1700000000.0 does not increase"),
    ("nan", "line 3, column fy_m_s2: nan is not a finite number"),
    ("text", "line 3, column fx_m_s2: 'abc' is not a number"),
    ("slow", "the sample rate is 10 Hz, below the 50 Hz"),
    ("in-g", "if it is in g, name the columns fx_g"),
    ("deg-s", "if it is in deg/s, name the columns wx_deg_s"),
    ("gravity-in-a", "that is a specific force (gravity included)"),
    ("ragged", "line 3: 6 values for 7 columns"),
    ("gap", "line 102: a gap of 1.010 s after t = 0.990 s"),
])
def test_csv_errors_name_line_column_and_units(tmp_path, case, words):
    ok = [f"{1.7e9 + k / 100:.3f},0.1,0,9.81,0,0,0.01" for k in range(200)]
    rows, header = list(ok), HEADER
    if case == "no-time":
        header = HEADER.replace("t_s", "time_ms_x")
    elif case == "no-omega":
        header = "t_s,fx_m_s2,fy_m_s2,fz_m_s2,p,q,r"
    elif case == "partial":
        header = HEADER.replace("fz_m_s2", "fz")
    elif case == "backwards":
        rows[2] = rows[0]
    elif case == "nan":
        rows[1] = rows[1].replace(",0,9.81", ",nan,9.81")
    elif case == "text":
        rows[1] = rows[1].replace(",0.1,", ",abc,", 1)
    elif case == "slow":
        rows = [f"{k / 10},0.1,0,9.81,0,0,0" for k in range(50)]
    elif case == "in-g":
        rows = [r.replace(",9.81,", ",1.0,") for r in ok]
    elif case == "deg-s":
        rows = [r.rsplit(",", 1)[0] + ",57.0" for r in ok]
    elif case == "gravity-in-a":
        header = HEADER.replace("f", "a")
    elif case == "ragged":
        rows[1] = rows[1].rsplit(",", 1)[0]
    elif case == "gap":
        rows = ok[:100] + [f"{1.7e9 + 2 + k / 100:.3f},0.1,0,9.81,0,0,0.01" for k in range(100)]
    with pytest.raises(InputError) as ei:
        telemetry_from_csv(_csv(tmp_path, header=header, rows=rows))
    assert words in str(ei.value), str(ei.value)


def test_mcap_imu_with_wall_clock_stamps_and_orientation():
    tel = telemetry_from_mcap(TELEMETRY / "aircraft.mcap")
    ref = aircraft()
    assert tel.t[0] == 0.0 and tel.duration == pytest.approx(55.0)
    np.testing.assert_allclose(tel.specific_force, ref.specific_force, atol=1e-12)
    np.testing.assert_allclose(tel.angular_velocity, ref.angular_velocity, atol=1e-12)
    np.testing.assert_allclose(tel.attitude, ref.attitude, atol=1e-9)


def _imu_and_odometry_mcap(path, *, imu_topics=("/imu",), orientation=False, odometry=True):
    from mcap.writer import Writer

    from planner.export.ros_msgs import SCHEMAS, CdrBuilder, encode_imu

    tel = aircraft()
    ns = np.round(tel.t * 1e9).astype(np.int64)
    buf = io.BytesIO()
    w = Writer(buf)
    w.start(profile="ros2", library="test")
    sid = w.register_schema("sensor_msgs/msg/Imu", "ros2msg", SCHEMAS["sensor_msgs/msg/Imu"].encode())
    oid = w.register_schema("nav_msgs/msg/Odometry", "ros2msg", b"(definition not needed by the reader)")
    from planner.cueing.telemetry import rotations_from_attitudes
    from planner.physics.transforms import quaternions_from_rotations

    q = quaternions_from_rotations(rotations_from_attitudes(tel.attitude))
    rows = encode_imu(ns, q if orientation else None, tel.angular_velocity, tel.specific_force, "imu")
    chans = [w.register_channel(t, "cdr", sid) for t in imu_topics]
    och = w.register_channel("/odom", "cdr", oid) if odometry else None
    for k in range(ns.size):
        for c in chans:
            w.add_message(c, log_time=int(ns[k]), publish_time=int(ns[k]), data=bytes(rows[k]))
        if och is not None and k % 2 == 0:  # at half the rate
            b = CdrBuilder()
            b.int32(int(ns[k] // 10**9))
            b.uint32(int(ns[k] % 10**9))
            b.string("odom")
            b.string("base_link")
            b.block(np.r_[0.0, 0.0, 100.0, q[k]], "<f8")
            b.block(np.zeros(36 + 6 + 36), "<f8")
            w.add_message(och, log_time=int(ns[k]), publish_time=int(ns[k]), data=b.bytes())
    w.finish()
    path.write_bytes(buf.getvalue())
    return tel


def test_mcap_attitude_from_odometry_when_the_imu_has_none(tmp_path):
    ref = _imu_and_odometry_mcap(tmp_path / "a.mcap")
    tel = telemetry_from_mcap(tmp_path / "a.mcap")
    assert tel.attitude is not None
    np.testing.assert_allclose(tel.attitude, ref.attitude, atol=2e-4)  # interpolated from half the rate
    _imu_and_odometry_mcap(tmp_path / "b.mcap", odometry=False)
    assert telemetry_from_mcap(tmp_path / "b.mcap").attitude is None


def test_mcap_topic_choice_and_errors(tmp_path):
    _imu_and_odometry_mcap(tmp_path / "two.mcap", imu_topics=("/imu/a", "/imu/b"))
    with pytest.raises(InputError, match=r"2 Imu topics \(/imu/a, /imu/b\): name one with --topic"):
        telemetry_from_mcap(tmp_path / "two.mcap")
    assert telemetry_from_mcap(tmp_path / "two.mcap", topic="/imu/b").duration == pytest.approx(55.0)
    with pytest.raises(InputError, match="no topic '/nope'"):
        telemetry_from_mcap(tmp_path / "two.mcap", topic="/nope")
    with pytest.raises(InputError, match="is a nav_msgs/msg/Odometry, not a sensor_msgs/msg/Imu"):
        telemetry_from_mcap(tmp_path / "two.mcap", topic="/odom")
    (tmp_path / "junk.mcap").write_bytes(b"not an mcap")
    with pytest.raises(InputError, match="not a readable MCAP"):
        telemetry_from_mcap(tmp_path / "junk.mcap")


def test_resampling_is_linear_on_the_own_time_base():
    t = 5.0 + np.arange(0, 101) / 50.0
    f = np.c_[t - 5.0, np.zeros_like(t), np.full_like(t, 9.81)]
    tel = Telemetry(t=t, specific_force=f, angular_velocity=np.zeros((t.size, 3)))
    u = tel.resampled(100.0)
    assert u.t.size == 201 and u.t[-1] == pytest.approx(2.0)
    np.testing.assert_allclose(u.specific_force[:, 0], u.t, atol=1e-12)


def test_fast_telemetry_does_not_alias_when_resampled():
    t = np.arange(0, 5.0, 0.001)  # 1 kHz: a 0.5 Hz motion and a 230 Hz vibration (at 100 Hz it would alias to 30 Hz)
    f = np.c_[np.sin(np.pi * t) + 2.0 * np.sin(2 * np.pi * 230 * t), 0 * t, np.full_like(t, 9.81)]
    tel = Telemetry(t=t, specific_force=f, angular_velocity=np.zeros((t.size, 3)))
    u = tel.resampled(100.0)
    inner = (u.t > 0.5) & (u.t < 4.5)
    np.testing.assert_allclose(u.specific_force[inner, 0], np.sin(np.pi * u.t[inner]), atol=0.01)
