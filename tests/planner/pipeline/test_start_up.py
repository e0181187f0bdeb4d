"""Start-up: the stop check's window extremes (`planner.pipeline.stops._Spans`) are exactly
the sliding filters they replace (scipy.ndimage's, which the planner no longer imports), and
toppra is imported without matplotlib (`planner.trajectory.toppra_import`)."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.ndimage import maximum_filter1d, minimum_filter1d

from planner.pipeline.stops import _Spans


def _filter_span(filter_, x, start, stop, fill):
    # the previous implementation, kept here as the oracle
    w = stop - start + 1
    pad = np.concatenate([x, np.full((stop + 1,) + x.shape[1:], fill)], axis=0)
    return filter_(pad, size=w, axis=0, origin=-(w // 2), mode="nearest")[start : start + x.shape[0]]


@pytest.mark.parametrize("shape", [(1,), (7,), (300,), (57, 9)])
def test_spans_equal_the_sliding_filters(shape):
    rng = np.random.default_rng(sum(shape))
    x = rng.normal(size=shape)
    longest = 40
    tmax, tmin = _Spans(x, np.maximum, 0.0, longest), _Spans(x, np.minimum, np.inf, longest)
    for start in range(0, longest + 1, 3):
        for stop in range(start, longest + 1, 2):
            assert np.array_equal(tmax(start, stop), _filter_span(maximum_filter1d, x, start, stop, 0.0))
            assert np.array_equal(tmin(start, stop), _filter_span(minimum_filter1d, x, start, stop, np.inf))


def test_planner_start_up_imports_neither_ndimage_nor_matplotlib():
    import subprocess
    import sys

    code = ("import sys; import planner.pipeline, planner.export, planner.verification.verify; "
            "from planner.trajectory.toppra_import import import_toppra; import_toppra(); "
            "print(sorted(m for m in sys.modules if m.startswith(('matplotlib', 'scipy.ndimage'))))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.strip()
    assert out == "[]"


def test_toppra_placeholders_give_the_real_matplotlib_even_inside_the_import_window():
    """toppra's `plt` resolves to the real pyplot afterwards; a placeholder used while the
    placeholders are still in sys.modules (another thread's `import matplotlib` then) takes
    them out and imports the real package instead of recursing."""
    import subprocess
    import sys

    code = (
        "import sys\n"
        "from planner.trajectory import toppra_import as ti\n"
        "ti._put_placeholders()\n"
        "import matplotlib\n"
        "assert isinstance(matplotlib, ti._Deferred)\n"
        "assert matplotlib.__version__ and not isinstance(sys.modules['matplotlib'], ti._Deferred)\n"
        "ti.import_toppra()\n"
        "import toppra.algorithm.algorithm as a\n"
        "import matplotlib.pyplot as real\n"
        "assert a.plt is real or a.plt.figure is real.figure\n"
        "print('ok')\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.stdout.strip() == "ok", out.stderr
    code = ("from planner.trajectory.toppra_import import import_toppra; import sys; t = import_toppra(); "
            "import toppra.algorithm.algorithm as a; assert 'matplotlib' not in sys.modules; "
            "import matplotlib.pyplot as real; assert a.plt.figure is real.figure; print('ok')")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.stdout.strip() == "ok", out.stderr
