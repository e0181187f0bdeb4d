"""Rider envelope, motion-sickness dose and interference (planner.verification.safety)."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from planner.base.errors import InfeasibleError, InputError
from planner.base.units import G0
from planner.model.ride import ride_from_document
from planner.pipeline.compile import compile_ride
from planner.verification.interference import point_box_distances, segment_box_distances, segment_distances
from planner.verification.safety import msdv_from_accelerations, wf_analog, wf_weighting
from tests.conftest import ride_doc

pts = arrays(np.float64, (4, 3), elements=st.floats(-2, 2, allow_nan=False))


def _brute_segments(p1, q1, p2, q2, n=801):
    u = np.linspace(0, 1, n)
    a = p1 + u[:, None] * (q1 - p1)
    b = p2 + u[:, None] * (q2 - p2)
    return np.sqrt(((a[:, None, :] - b[None, :, :]) ** 2).sum(-1)).min()


@settings(max_examples=150, deadline=None)
@given(pts)
def test_segment_distance_agrees_with_brute_force(P):
    p1, q1, p2, q2 = P
    d = float(segment_distances(p1, q1, p2, q2))
    brute = _brute_segments(p1, q1, p2, q2)
    step = max(np.linalg.norm(q1 - p1), np.linalg.norm(q2 - p2)) / 800
    assert d <= brute + 1e-9 and brute - d <= step


@settings(max_examples=150, deadline=None)
@given(pts)
def test_segment_box_distance_agrees_with_brute_force(P):
    p, q, c, h = P[0], P[1], P[2] * 0.3, np.abs(P[3]) * 0.3 + 0.01
    d = segment_box_distances(p, q, c, h)
    u = np.linspace(0, 1, 20001)
    brute = point_box_distances(p + u[:, None] * (q - p), c, h).min()
    assert abs(float(d) - brute) <= np.linalg.norm(q - p) / 20000 + 1e-9


def test_wf_digital_filter_matches_the_iso_analog_weighting():
    from scipy import signal

    fs = 50.0
    f = np.array([0.05, 0.1, 0.16, 0.25, 0.4, 0.63, 1.0])
    _, hd = signal.sosfreqz(wf_weighting(fs), worN=f, fs=fs)
    b, a = wf_analog()
    _, ha = signal.freqs(b, a, worN=2 * np.pi * f)
    np.testing.assert_allclose(np.abs(hd), np.abs(ha), rtol=1e-2)
    # ISO 2631-1 weighting factors of Wf (its table, third-octave centres): 0.695, 1.006, 0.854
    np.testing.assert_allclose(np.abs(ha[[1, 2, 3]]), [0.695, 1.006, 0.854], atol=2e-3)


@pytest.mark.parametrize("fs, seconds", [(50.0, 3.0), (50.0, 180.0), (100.0, 40.0)])
def test_weighting_and_filter_match_scipy(fs, seconds):
    """The closed-form bilinear sections and the FFT filter against scipy.signal's
    bilinear_zpk and sosfilt (the oracle)."""
    from scipy import signal

    from planner.verification.safety import sos_filter

    b, a = wf_analog()
    z, p, k = signal.tf2zpk(b, a)
    ref = signal.zpk2sos(*signal.bilinear_zpk(z, p, k, fs=fs))
    f = np.geomspace(0.01, 0.45 * fs, 200)
    np.testing.assert_allclose(np.abs(signal.sosfreqz(wf_weighting(fs), worN=f, fs=fs)[1]),
                               np.abs(signal.sosfreqz(ref, worN=f, fs=fs)[1]), rtol=1e-9, atol=1e-12)
    rng = np.random.default_rng(1)
    x = np.cumsum(rng.normal(size=(int(seconds * fs), 3)), axis=0)
    y = sos_filter(wf_weighting(fs), x, fs)
    np.testing.assert_allclose(y, signal.sosfilt(ref, x, axis=0), atol=1e-9 * np.abs(x).max())


def test_msdv_of_a_sine_is_its_weighted_rms_times_root_time():
    from scipy import signal

    fs, f0, A, T = 1000.0, 0.2, 2.0, 300.0
    t = np.arange(int(T * fs)) / fs
    acc = (A * np.sin(2 * np.pi * f0 * t))[:, None]
    b, a = wf_analog()
    gain = abs(signal.freqs(b, a, worN=[2 * np.pi * f0])[1][0])
    expected = A * gain * np.sqrt(T / 2)
    assert msdv_from_accelerations(acc, fs)[0] == pytest.approx(expected, rel=0.03)


def _fails_verification(doc, name, **safety):
    """Compile `doc` with the rig's settings, then verify its track against a rig document with
    stricter `safety` settings: the verifier's own check `name` fails (the planner plans to, or
    refuses against, the settings it compiles with, so a failing track has to be made this way)."""
    from planner.verification.verify import verify_track

    c = compile_ride(ride_from_document(doc))
    rig_doc = c.bundle.rig_doc | {"safety": c.bundle.rig_doc["safety"] | safety}
    rep = verify_track(c.track, rig_doc, c.bundle.limits)
    bad = {ch["name"]: ch for ch in rep["checks"] if not ch["ok"]}
    assert not rep["ok"] and name in bad, list(bad)
    return bad[name], bad[name]["message"]


def test_the_verifier_names_a_rider_envelope_beyond_its_levels():
    doc = ride_doc(keyframes=[{"pose": [-0.3, 0, 1.5, 0, 0, 0]}, {"pose": [0.3, 0, 1.5, 0, 0, 0]}])
    chk, msg = _fails_verification(doc, "rider_gx", envelope=_envelope({"x": {"max": [[0.0, 0.2]], "min": [[0.0, -0.2]]}}))
    assert chk["worst"] > 0 and chk["time_s"] is not None and "rider Gx" in msg and "allowed" in msg


def _envelope(over):
    from planner.model.safety import SafetyFile

    env = SafetyFile().model_dump(mode="json")["envelope"]
    return env | over


def test_a_planned_ride_stays_in_a_tightened_rider_envelope():
    """The timing plans the rider envelope: braking hard under a 0.6 envelope compiles and stays
    inside the sustained levels (it failed verification when only the cables were planned)."""
    doc = ride_doc(keyframes=[{"pose": [-0.3, 0, 1.5, 0, 0, 0]}, {"pose": [0.3, 0, 1.5, 0, 0, 0]}], safety={"envelope_scale": 0.6})
    c = compile_ride(ride_from_document(doc))
    gx = c.verification["safety"]["peak_g"]["x"]
    assert c.bundle.verified and max(abs(gx[0]), abs(gx[1])) <= 0.6 * 0.5 + 0.02


def test_a_high_dose_is_refused_before_sampling_with_the_segments_that_give_it():
    doc = ride_doc(keyframes=[{"pose": [0, 0, 1.5, 0, 0, 0]},
                              {"motion": "sine", "duration": 60, "amplitude": [0, 0, 0.5, 0, 0, 0], "omega_rad_s": [0, 0, 1.2566, 0, 0, 0],
                               "phase_deg": [0, 0, 0, 0, 0, 0], "ramp": 3}], safety={"msdv_max_m_s15": 3.0})
    with pytest.raises(InfeasibleError) as e:
        compile_ride(ride_from_document(doc))
    rep = e.value.report
    assert rep["kind"] == "motion-sickness dose" and rep["constraint"] == "msdv_z" and rep["value"] > 3.0
    assert rep["contributions"][0]["segment"] == 0 and rep["contributions"][0]["share"] > 0.99 and "motion-sickness dose" in str(e.value)


def test_the_verifiers_dose_agrees_with_the_planners():
    doc = ride_doc(keyframes=[{"pose": [0, 0, 1.5, 0, 0, 0]},
                              {"motion": "sine", "duration": 60, "amplitude": [0, 0, 0.5, 0, 0, 0], "omega_rad_s": [0, 0, 1.2566, 0, 0, 0],
                               "phase_deg": [0, 0, 0, 0, 0, 0], "ramp": 3}])
    from planner.pipeline.context import Context
    from planner.pipeline.ride_checks import dose_of_segments

    c = compile_ride(ride_from_document(doc))
    planned = dose_of_segments(Context(c.rig, c.limits, c.ride.planning), c.segments)[0]
    verified = np.array([c.verification["safety"]["msdv_m_s15"][ax] for ax in "xyz"])
    assert verified[2] > 3.0
    np.testing.assert_allclose(planned, verified, rtol=0.02, atol=0.01)
    chk, msg = _fails_verification(doc, "msdv_z", msdv_max_m_s15=3.0)
    assert chk["worst"] > 3.0 and "motion-sickness dose" in msg


def test_cables_closer_than_the_clearance_are_named_before_any_timing():
    doc = ride_doc(keyframes=[{"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": [0.2, 0.1, 1.6, 20, 10, 10]}], safety={"clearance_m": 0.62})
    with pytest.raises(InfeasibleError) as e:
        compile_ride(ride_from_document(doc))
    rep = e.value.report
    assert rep["constraint"] == "cable_cable_clearance" and rep["value"] < 0.62 and rep["timing_can_help"] is False
    assert rep["keyframes"] == [0, 1] and len(rep["pose"]) == 6


def test_the_verifier_names_cables_closer_than_the_clearance():
    doc = ride_doc(keyframes=[{"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": [0.2, 0.1, 1.6, 20, 10, 10]}])
    chk, msg = _fails_verification(doc, "cable_cable_clearance", clearance_m=0.62)
    assert chk["worst"] < 0.62 and "between cables" in msg and chk["time_s"] is not None


def test_a_ride_cannot_loosen_the_rigs_safety():
    for over in ({"envelope_scale": 1.5}, {"msdv_max_m_s15": 100.0}, {"clearance_m": 0.0}):
        with pytest.raises(InputError):
            compile_ride(ride_from_document(ride_doc(safety=over)))


def test_rider_g_at_rest_is_one_g_up(compiled_rides):
    c = compiled_rides["car_braking"]
    s = c.verification["safety"]
    assert s["peak_g"]["z"][0] < 1.0 + 1e-6 < s["peak_g"]["z"][1] + 1e-3
    assert G0 == pytest.approx(9.80665)


def test_cable_body_pruning_keeps_the_exact_minimum():
    from planner.verification.interference import cable_body_distances

    rng = np.random.default_rng(3)
    p, q = rng.uniform(-2, 2, (500, 9, 3)), rng.uniform(-2, 2, (500, 9, 3))
    c, h = np.array([0.1, 0.0, 0.2]), np.array([0.3, 0.2, 0.25])
    exact = segment_box_distances(p, q, c, h)
    pruned = cable_body_distances(p, q, c, h)
    assert pruned.min() == exact.min() and np.argmin(pruned) == np.argmin(exact)
    assert np.all(pruned >= exact - 1e-12)


@pytest.mark.parametrize("seed", range(4))
def test_coherent_minimum_is_exact_along_a_motion(seed):
    """Smooth random motions of nine segments: `coherent_minimum` finds the exact least
    distance and where it is, and every other entry is a lower bound of its own value."""
    from planner.verification.interference import coherent_minimum, displacements

    rng = np.random.default_rng(seed)
    K = 3000
    t = np.linspace(0, 1, K)[:, None, None]
    freq = rng.uniform(0.5, 6, (1, 9, 3))
    a = rng.uniform(-1.5, 1.5, (1, 9, 3)) + 0.6 * np.sin(2 * np.pi * freq * t + rng.uniform(0, 6, (1, 9, 3)))
    b = rng.uniform(-1.5, 1.5, (1, 9, 3)) + 0.6 * np.cos(2 * np.pi * freq[:, ::-1] * t)
    c, h = np.array([0.1, 0.0, 0.2]), np.array([0.3, 0.2, 0.25])
    exact = segment_box_distances(a, b, c, h)
    got = coherent_minimum(lambda k, j: segment_box_distances(a[k, j], b[k, j], c, h),
                           lambda k0: np.maximum(displacements(a, k0), displacements(b, k0)), K, 9, stride=25)
    assert got.min() == exact.min() and np.argmin(got) == np.argmin(exact)
    assert np.all(got <= exact + 1e-12)
    assert np.count_nonzero(got == exact) < exact.size  # it did skip work
    # two segments' distance: both move
    I, J = np.array([(0, 1), (2, 5), (3, 8)]).T
    exact2 = segment_distances(a[:, I], b[:, I], a[:, J], b[:, J])
    got2 = coherent_minimum(lambda k, j: segment_distances(a[k, I[j]], b[k, I[j]], a[k, J[j]], b[k, J[j]]),
                            lambda k0: (m := np.maximum(displacements(a, k0), displacements(b, k0)))[:, I] + m[:, J], K, 3, stride=25)
    assert got2.min() == exact2.min() and np.argmin(got2) == np.argmin(exact2) and np.all(got2 <= exact2 + 1e-12)


# -- reductions by blocks (the verification by blocks, issue 17) ---------------------------------


@st.composite
def _split(draw, n: int):
    """Fixed-size blocks from 0 (as the verification cuts them) or arbitrary cuts: [(b0, b1)]."""
    if draw(st.booleans()):
        size = draw(st.integers(1, max(1, n)))
        return [(a, min(n, a + size)) for a in range(0, n, size)]
    cuts = sorted(set(draw(st.lists(st.integers(1, max(1, n - 1)), max_size=8))) - {0, n}) if n > 1 else []
    edges = [0, *cuts, n]
    return [(a, b) for a, b in zip(edges[:-1], edges[1:])]


@st.composite
def _blocked_array(draw):
    n = draw(st.integers(1, 60))
    cols = draw(st.sampled_from([None, 1, 3]))
    shape = (n,) if cols is None else (n, cols)
    # few distinct values (ties) and now and then a NaN: numpy's argmax order decides
    x = draw(arrays(np.float64, shape, elements=st.sampled_from([-1.0, 0.0, 0.5, 2.0, -0.0, np.nan] if draw(st.booleans()) else [0.0, 1.0, 2.0])))
    return x, draw(_split(n))


@settings(max_examples=300, deadline=None)
@given(_blocked_array(), st.sampled_from(["max", "min"]))
def test_the_worst_of_blocks_is_the_worst_of_the_whole_array(case, kind):
    """Max (min) with the first index over blocks in order: exactly numpy's argmax (argmin) over
    the whole array, row-major with the column, ties and NaNs included."""
    from planner.verification.safety import arg_best, first_best

    x, blocks = case
    v, k, c = first_best([arg_best(x[b0:b1], b0, kind) for b0, b1 in blocks], kind)
    i = int(np.argmax(x) if kind == "max" else np.argmin(x))
    want = (i, None) if x.ndim == 1 else divmod(i, x.shape[1])
    assert (k, c) == want
    assert np.array_equal(v, x.flat[i], equal_nan=True)


@settings(max_examples=300, deadline=None)
@given(st.integers(1, 80).flatmap(lambda n: st.tuples(arrays(bool, n), _split(n))))
def test_the_longest_run_of_blocks_is_that_of_the_whole_mask(case):
    """The envelope's longest run and its start from the blocks' run summaries: exactly
    `longest_runs` over the whole mask (runs across any number of blocks, all-True blocks)."""
    from planner.verification.safety import join_runs, longest_runs, run_summary

    mask, blocks = case
    n, k = join_runs(blocks, [run_summary(mask[b0:b1], b0) for b0, b1 in blocks])
    longest, start = longest_runs(mask, 0.001)
    assert (float(n * 0.001) if n else 0.0, k if n else -1) == (longest, start)


@settings(max_examples=200, deadline=None)
@given(st.integers(1, 200).flatmap(lambda n: st.tuples(arrays(np.float64, (n, 3), elements=st.floats(-50, 50)), _split(n))),
       st.sampled_from([1, 3, 20]))
def test_the_dose_means_of_blocks_are_those_of_the_whole_track(case, step):
    """The block means of G for the dose, from the blocks' pieces (groups shared by two or more
    blocks put together): the same array, to the bit, as over the whole track."""
    from planner.verification.safety import dose_pieces, group_means, join_dose

    x, blocks = case
    used = (x.shape[0] // step) * step
    got = join_dose([p for b0, b1 in blocks for p in dose_pieces(x[b0:b1], b0, used, step)], step, 3)
    assert np.array_equal(got, group_means(x[:used], step))
