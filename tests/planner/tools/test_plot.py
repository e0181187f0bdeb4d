"""`plot_track`: one unit per axis, the track's cable names, files with the umask's mode."""

import os
import stat

import pytest


@pytest.mark.slow
def test_plots_label_cables_by_name_and_keep_units_apart(compiled_rides, tmp_path, monkeypatch):
    from matplotlib.figure import Figure

    from planner.tools.plot import plot_track

    seen = {}
    save = Figure.savefig

    def spy(self, *a, **k):
        seen[len(seen)] = [(ax.get_ylabel(), [t.get_text() for t in (ax.get_legend().get_texts() if ax.get_legend() else [])])
                           for ax in self.axes]
        return save(self, *a, **k)

    monkeypatch.setattr(Figure, "savefig", spy)
    c = compiled_rides["paper_5_3_sine"]
    names = tuple(f"winch_{i}" for i in range(1, 10))
    old = os.umask(0o022)
    try:
        files = plot_track(c.track, c.rig, tmp_path / "new" / "dir", title="t", cable_names=names)
    finally:
        os.umask(old)
    assert all(stat.S_IMODE(f.stat().st_mode) == 0o644 for f in files)
    pose = seen[0]
    assert [y for y, _ in pose] == ["position [m]", "orientation [deg]"]
    assert pose[0][1] == ["x", "y", "z"] and pose[1][1] == ["alpha", "beta", "gamma"]
    for axes in seen.values():
        for ylabel, _ in axes:
            assert not ("[m]" in ylabel and "deg" in ylabel)
    lengths = seen[1][0]
    assert lengths[0] == "cable length [m]" and lengths[1] == list(names)
