"""End-to-end tests of the authoring tool in a real Chromium against a real `vss serve`.

Every test fails on a console error or an uncaught exception in the page (the network log of an
HTTP status a test provokes on purpose, e.g. the 412 of a stale ETag, is allowed by that test).
With VSS_UPDATE_SCREENSHOTS=1 the editor and playback screenshots of the README are rewritten
(docs/screenshots/); otherwise they go to the test's temporary directory."""

from __future__ import annotations

import hashlib
import io
import json
import os
import re
import time
from pathlib import Path

import pytest

pytestmark = [pytest.mark.browser, pytest.mark.xdist_group("browser")]

ROOT = Path(__file__).resolve().parents[2]
SHOTS = ROOT / "docs" / "screenshots"


class Console:
    def __init__(self, page):
        self.errors: list[str] = []
        self.allowed: list[str] = []
        page.on("console", self._on_console)
        page.on("pageerror", lambda e: self.errors.append(f"uncaught: {e}"))

    def _on_console(self, msg):
        if msg.type == "error":
            self.errors.append(msg.text)

    def allow(self, pattern: str) -> None:
        self.allowed.append(pattern)

    def check(self) -> None:
        bad = [e for e in self.errors if not any(re.search(p, e) for p in self.allowed)]
        assert not bad, f"console errors: {bad}"


@pytest.fixture
def page(chromium, web, request):
    ctx = chromium.new_context(viewport={"width": 1440, "height": 1000}, accept_downloads=True)
    pg = ctx.new_page()
    pg.set_default_timeout(30_000)
    pg.console = Console(pg)
    yield pg
    try:
        pg.console.check()
    finally:
        ctx.close()


def sign_in(pg, web) -> None:
    pg.goto(web.url + "/")
    pg.get_by_label("API key").fill(web.key)
    pg.get_by_role("button", name="Sign in").click()
    pg.get_by_role("table", name="Rides").wait_for()


def new_ride(web, doc: dict) -> str:
    with web.client() as c:
        r = c.post("/v1/rides", json=doc)
        assert r.status_code == 201, r.text
        return r.json()["id"]


def sample(web, name: str) -> dict:
    with web.client() as c:
        items = c.get("/v1/rides", params={"limit": 100}).json()["items"]
    doc = next(r for r in items if r["name"] == name)
    return {k: v for k, v in doc.items() if k not in ("id", "revision", "created", "updated")}


def open_ride(pg, web, ride_id: str) -> None:
    pg.goto(f"{web.url}/#/ride/{ride_id}")
    if pg.get_by_label("API key").count():
        pg.get_by_label("API key").fill(web.key)
        pg.get_by_role("button", name="Sign in").click()
    pg.get_by_role("table", name="Keyframes").wait_for()
    pg.wait_for_function("() => window.__vss && window.__vss.store.revision > 0")


def canvas_stats(pg) -> tuple[float, bytes]:
    """Pixel variance of a screenshot of the 3-D canvas (and its bytes)."""
    import numpy as np
    from PIL import Image

    png = pg.locator("canvas[data-testid=scene]").screenshot()
    return float(np.asarray(Image.open(io.BytesIO(png)).convert("L"), dtype=float).var()), png


def shot(pg, name: str, tmp_path: Path, **kw) -> None:
    out = SHOTS if os.environ.get("VSS_UPDATE_SCREENSHOTS") == "1" else tmp_path
    out.mkdir(parents=True, exist_ok=True)
    pg.screenshot(path=str(out / name), **kw)


def compile_and_wait(pg, timeout=120_000) -> list[str]:
    """Click Compile; collect the stages the progress bar shows until verified or failed."""
    pg.evaluate("""() => {
        window.__stages = [];
        const seen = () => { const s = document.querySelector('.compile .stage'); if (s) { const t = s.dataset.stage || s.textContent; if (window.__stages.at(-1) !== t) window.__stages.push(t); } };
        window.__stageObs = new MutationObserver(seen);
        window.__stageObs.observe(document.body, {subtree: true, childList: true, characterData: true, attributes: true});
    }""")
    pg.get_by_role("button", name="Compile", exact=True).click()
    pg.wait_for_selector("[data-testid=verified], [data-testid=compile-failed]", timeout=timeout)
    return pg.evaluate("() => { window.__stageObs.disconnect(); return window.__stages; }")


# ----------------------------------------------------------------------------------------- tests


def test_sign_in_is_for_this_tab_only(page, web, chromium):
    page.goto(web.url + "/")
    assert page.get_by_label("API key").is_visible()
    page.console.allow(r"status of 401")
    page.get_by_label("API key").fill("vss_not_a_key")
    page.get_by_role("button", name="Sign in").click()
    page.get_by_text("This API key is not known to the service.").wait_for()
    page.get_by_label("API key").fill(web.key)
    page.get_by_role("button", name="Sign in").click()
    page.get_by_role("table", name="Rides").wait_for()
    assert page.evaluate("() => sessionStorage.getItem('vss.apiKey')") == web.key
    assert page.evaluate("() => localStorage.getItem('vss.apiKey')") is None
    for name in ("paper_5_3_sine", "ptp_tour", "car_chicane"):
        assert page.get_by_role("link", name=name, exact=True).count() == 1
    other = page.context.new_page()  # another tab: not signed in
    other.goto(web.url + "/")
    assert other.get_by_label("API key").is_visible()
    other.close()


def test_edit_compile_verify_play_plot_and_download(page, web, tmp_path):
    """Open a sample ride, edit a keyframe in the table, compile (progress, then verified),
    the 3-D view draws and changes when scrubbing, nine tension series, the MCAP's sha256."""
    sign_in(page, web)
    page.get_by_role("link", name="ptp_tour", exact=True).click()
    page.get_by_role("table", name="Keyframes").wait_for()
    page.wait_for_function("() => window.__vss && window.__vss.store.revision > 0")
    rev0 = page.evaluate("() => window.__vss.store.revision")
    cell = page.get_by_label("keyframes[0].pose[0]")
    assert cell.input_value() == "0.3"
    cell.fill("0.25")
    page.get_by_label("keyframes[0].pose[1]").click()  # the ghost of keyframe 0, with its statics
    page.get_by_test_id("dirty").wait_for()
    page.wait_for_selector("[data-testid=readout][data-feasible=true]")
    assert "Static tension margin" in page.get_by_test_id("margin").inner_text()
    var0, _ = canvas_stats(page)
    assert var0 > 50, f"the 3-D view looks blank (pixel variance {var0:.1f})"
    shot(page, "editor.png", tmp_path)

    stages = compile_and_wait(page)
    assert page.get_by_test_id("verified").inner_text() == "verified", page.get_by_test_id("compile-error").inner_text()
    assert len(stages) >= 2 and stages[-1] in ("done", "export", "verify", "tensions", "sampling", "timing", "segments"), stages
    assert page.evaluate("() => window.__vss.store.revision") == rev0 + 1  # saved with If-Match first
    summary = page.get_by_test_id("summary").inner_text()
    for word in ("Duration", "Longest safe stop", "Peak rider G", "MSDV"):
        assert word.lower() in summary.lower()
    assert page.get_by_role("table", name="Segments").locator("tbody tr").count() >= 5

    # the track: plots with nine tension series, then the 3-D view follows the playhead
    page.get_by_role("link", name="Download MCAP").wait_for()
    page.wait_for_function("() => window.__vss.plots() && window.__vss.plots().count === 5")
    counts = page.evaluate("() => window.__vss.plots().seriesCounts()")
    assert counts == {"lengths": 9, "speeds": 9, "tensions": 9, "riderG": 3, "msdv": 3}, counts
    assert page.locator("[data-plot=tensions] .u-legend .u-series").count() == 10  # t and cable_1..9
    assert page.locator("[data-plot=tensions] canvas").count() == 1
    page.locator("table.kf td.idx").first.click()  # keep a selection: ghost + track both drawn
    page.keyboard.press("Escape")
    page.evaluate("() => window.__vss.playback.seek(0)")
    _, png0 = canvas_stats(page)
    page.get_by_label("Scrub").fill("1.8")
    page.wait_for_function("() => Math.abs(window.__vss.playback.time - 1.8) < 1e-6")
    var1, png1 = canvas_stats(page)
    assert var1 > 50 and png1 != png0, "the 3-D view did not change when scrubbing"
    # space bar plays (focus off the inputs), then pauses
    page.locator("h2", has_text="Plots").click()
    page.keyboard.press("Space")
    page.wait_for_function("() => window.__vss.playback.playing")
    time.sleep(0.6)
    page.keyboard.press("Space")
    t = page.evaluate("() => window.__vss.playback.time")
    assert 1.9 < t <= 7.3, t
    # rider G and MSDV computed here agree with the verification report
    got = page.evaluate("""() => { const t = window.__vss.store.track; const last = a => a[a.length - 1];
        return {msdv: t.msdv.map(last), peakZ: Math.max(...t.riderG[2])}; }""")
    with web.client() as c:
        job = [j for j in c.get("/v1/jobs", params={"kind": "compile"}).json() if j["state"] == "succeeded"][-1]
    safety = job["report"]["verification"]["safety"]
    for i, ax in enumerate("xyz"):
        assert abs(got["msdv"][i] - safety["msdv_m_s15"][ax]) <= 2e-3 * max(1, safety["msdv_m_s15"][ax])
    assert abs(got["peakZ"] - safety["peak_g"]["z"][1]) < 1e-4
    page.evaluate("() => window.__vss.playback.seek(2.4)")
    shot(page, "playback.png", tmp_path, full_page=True)

    # Download MCAP: the file's sha256 is the ETag of /v1/jobs/{id}/track.mcap
    with page.expect_download() as dl:
        page.get_by_role("link", name="Download MCAP").click()
    data = Path(dl.value.path()).read_bytes()
    with web.client() as c:
        etag = c.head(job["track_url"]).headers.get("etag") or c.get(job["track_url"]).headers["etag"]
    assert hashlib.sha256(data).hexdigest() == etag.strip('"') == job["track_sha256"]
    assert dl.value.suggested_filename.endswith(".mcap") and data[:5] == b"\x89MCAP"
    with page.expect_download() as rep:
        page.get_by_role("link", name="Download report").click()
    assert json.loads(Path(rep.value.path()).read_text())["ok"] is True

    # an edit compiled again: its track loads in the worker that the first compile started
    # (started with that compile, ahead of its track), and is the new job's file
    first_job = page.evaluate("() => window.__vss.store.track.jobId")
    page.get_by_label("keyframes[0].pose[0]").fill("0.2")
    page.get_by_test_id("dirty").wait_for()
    compile_and_wait(page)
    assert page.get_by_test_id("verified").inner_text() == "verified"
    page.wait_for_function(f"() => window.__vss.store.track && window.__vss.store.track.jobId !== {json.dumps(first_job)}")
    second = page.evaluate("() => ({starts: window.__vss.store.trackWorkerStarts, sha: window.__vss.store.track.sha256, "
                           "job: window.__vss.store.track.jobId})")
    with web.client() as c:
        assert second["sha"] == c.get(f"/v1/jobs/{second['job']}").json()["track_sha256"]
    assert second["starts"] == 1, second


def test_a_track_worker_that_cannot_start_is_reported_not_waited_for(page, web):
    """The track worker starts with the compile, ahead of its track: when its script cannot load
    (a service upgraded under an open tab), the track's load starts another and says it failed,
    instead of waiting for a worker that is gone."""
    doc = sample(web, "ptp_tour")
    doc["name"] = "e2e no worker"
    open_ride(page, web, new_ride(web, doc))
    page.context.route("**/trackWorker-*.js", lambda route: route.abort())
    compile_and_wait(page)
    assert page.get_by_test_id("verified").inner_text() == "verified"
    page.get_by_text("Track worker:").wait_for(timeout=30_000)
    assert page.evaluate("() => window.__vss.store.trackWorkerStarts") == 2
    assert page.evaluate("() => window.__vss.store.track") is None


def test_infeasible_edits_show_at_their_keyframe(page, web):
    """A pose outside the workspace is flagged before any compile, and the compile's error lands
    on its row; an authored segment that is too fast offers 'use the minimum', which verifies."""
    doc = sample(web, "ptp_tour")
    doc["name"] = "e2e infeasible"
    rid = new_ride(web, doc)
    open_ride(page, web, rid)
    page.get_by_label("keyframes[1].pose[2]").fill("2.9")
    page.wait_for_selector("[data-testid=readout][data-feasible=false]")
    assert "Outside the feasible workspace" in page.get_by_test_id("margin").inner_text()
    page.wait_for_selector("tr[data-index='1'] .dot[data-feasible=false]")
    compile_and_wait(page)
    assert page.get_by_test_id("compile-failed").is_visible()
    line = page.locator("tr.err-line[data-error-index='1']")
    assert "wrench-feasible" in line.inner_text() and "keyframes[1]" in line.inner_text()
    assert page.get_by_label("keyframes[1].pose[2]").get_attribute("class") == "invalid"
    assert "keyframes[1] is outside the wrench-feasible workspace" in page.get_by_test_id("compile-error").inner_text()

    fast = {"format": "vss-ride/1", "name": "e2e too fast", "rig": "williams2007", "output_rate_hz": 200,
            "keyframes": [{"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": [0.4, 0, 1.7, 10, 0, 0], "t": 0.4}]}
    open_ride(page, web, new_ride(web, fast))
    compile_and_wait(page)
    err = page.get_by_test_id("compile-error").inner_text()
    assert "as authored breaks" in err and "minimum feasible duration" in err
    line = page.locator("tr.err-line[data-error-index='1']")
    assert "keyframes[1].t" in line.inner_text()
    page.get_by_role("button", name=re.compile(r"^Use the minimum")).click()
    assert page.get_by_label("keyframes[1].t").input_value() == ""  # planned now: jerk-limited, time-optimal
    compile_and_wait(page)
    assert page.get_by_test_id("verified").is_visible()


def test_a_stale_etag_shows_the_conflict(page, web):
    doc = sample(web, "paper_5_3_sine")
    doc["name"] = "e2e conflict"
    rid = new_ride(web, doc)
    open_ride(page, web, rid)
    # another client saves a new revision meanwhile
    with web.client() as c:
        r = c.get(f"/v1/rides/{rid}")
        other = {k: v for k, v in r.json().items() if k not in ("id", "revision", "created", "updated")}
        other["description"] = "changed by someone else"
        assert c.put(f"/v1/rides/{rid}", json=other, headers={"If-Match": r.headers["etag"]}).status_code == 200
    page.console.allow(r"status of 412")
    page.get_by_label("keyframes[0].pose[2]").fill("1.45")
    page.keyboard.press("Control+s")
    banner = page.get_by_test_id("conflict")
    banner.wait_for()
    assert "changed elsewhere" in banner.inner_text() and "revision 2" in banner.inner_text()
    assert page.get_by_test_id("dirty").is_visible()  # nothing lost yet
    page.get_by_role("button", name="Reload (discard my changes)").click()
    page.wait_for_function("() => window.__vss.store.revision === 2 && !window.__vss.store.conflict")
    assert page.get_by_label("keyframes[0].pose[2]").input_value() == "1.5"
    page.get_by_role("tab", name="Ride settings").click()
    assert page.get_by_label("description").input_value() == "changed by someone else"


def test_everyday_editing(page, web, tmp_path):
    """Undo/redo, the source view round trip, drafts kept across a reload, export and import,
    the shortcuts list."""
    doc = sample(web, "ptp_tour")
    doc["name"] = "e2e everyday"
    rid = new_ride(web, doc)
    open_ride(page, web, rid)
    z = page.get_by_label("keyframes[2].pose[2]")
    z.fill("1.35")
    page.locator("h2", has_text="Plots").click()
    page.keyboard.press("Control+z")
    assert z.input_value() == "1.3"
    page.keyboard.press("Control+Shift+z")
    assert z.input_value() == "1.35"
    # the table's edit is in the YAML; a YAML edit is in the table
    page.get_by_role("tab", name="Source").click()
    src = page.get_by_label("Ride source")
    text = src.input_value()
    assert "pose: [0, -0.3, 1.35, -10, -5, 0]" in text, text
    src.fill(text.replace("hold: 0.5", "hold: 0.75", 1))
    page.get_by_role("tab", name="Keyframes").click()
    assert page.get_by_label("keyframes[0].hold").input_value() == "0.75"
    page.get_by_role("tab", name="Source").click()
    page.get_by_role("button", name="JSON", exact=True).click()
    assert json.loads(page.get_by_label("Ride source").input_value())["keyframes"][0]["hold"] == 0.75
    page.get_by_role("tab", name="Keyframes").click()
    # the unsaved draft survives a reload of the page
    page.wait_for_timeout(500)
    page.reload()
    page.get_by_test_id("draft").wait_for()
    page.get_by_role("button", name="Restore draft").click()
    assert page.get_by_label("keyframes[2].pose[2]").input_value() == "1.35"
    # export, then import it back over a changed document
    with page.expect_download() as dl:
        page.get_by_role("button", name="Export YAML").click()
    exported = Path(dl.value.path()).read_text()
    assert "name: e2e everyday" in exported and "hold: 0.75" in exported
    page.get_by_label("keyframes[1].pose[0]").fill("-0.1")
    f = tmp_path / "ride.yaml"
    f.write_text(exported)
    with page.expect_file_chooser() as fc:
        page.get_by_role("button", name="Import…").click()
    fc.value.set_files(str(f))
    page.wait_for_function("() => document.querySelector('[aria-label=\"keyframes[1].pose[0]\"]').value === '-0.2'")
    # save clears the draft; keyboard: shortcuts list, selection, new keyframe, delete
    page.keyboard.press("Control+s")
    page.wait_for_function("() => !window.__vss.store.dirty && window.__vss.store.revision === 2")
    assert page.evaluate(f"() => localStorage.getItem('vss.draft.{rid}')") is None
    # drag a timed keyframe on the timeline to retime it (one undo step)
    marker = page.locator("g.marker.timed[data-index='2']")
    box = marker.bounding_box()
    page.mouse.move(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)
    page.mouse.down()
    page.mouse.move(box["x"] + box["width"] / 2 + 30, box["y"] + box["height"] / 2, steps=5)
    page.mouse.move(box["x"] + box["width"] / 2 + 60, box["y"] + box["height"] / 2, steps=5)
    page.mouse.up()
    t2 = float(page.get_by_label("keyframes[2].t").input_value())
    assert t2 > 6.05, t2
    page.locator("h2", has_text="Plots").click()
    page.keyboard.press("Control+z")
    assert page.get_by_label("keyframes[2].t").input_value() == "6"
    page.keyboard.press("?")
    dialog = page.get_by_role("dialog", name="Keyboard shortcuts")
    assert "play / pause" in dialog.inner_text() and "undo" in dialog.inner_text()
    page.keyboard.press("Escape")
    page.keyboard.press("j")
    page.keyboard.press("n")
    assert page.locator("table.kf tbody tr[data-index]").count() == 4
    page.keyboard.press("Delete")
    assert page.locator("table.kf tbody tr[data-index]").count() == 3


def test_library_writes_use_etags(page, web):
    doc = sample(web, "car_braking")
    doc["name"] = "e2e library"
    rid = new_ride(web, doc)
    sign_in(page, web)
    row = page.locator("tr[data-ride='e2e library']")
    row.get_by_role("button", name="Duplicate").click()
    page.locator("tr[data-ride='e2e library (copy)']").wait_for()
    row.get_by_role("button", name="Rename").click()
    page.get_by_label("New name").fill("e2e renamed")
    page.get_by_label("New name").press("Enter")
    page.locator("tr[data-ride='e2e renamed']").wait_for()
    with web.client() as c:
        assert c.get(f"/v1/rides/{rid}").json()["revision"] == 2
        r = c.get(f"/v1/rides/{rid}")  # someone else renames it again: the list is stale now
        d = {k: v for k, v in r.json().items() if k not in ("id", "revision", "created", "updated")}
        d["name"] = "e2e renamed elsewhere"
        c.put(f"/v1/rides/{rid}", json=d, headers={"If-Match": r.headers["etag"]})
    page.once("dialog", lambda dlg: dlg.accept())
    page.locator("tr[data-ride='e2e renamed']").get_by_role("button", name="Delete").click()
    page.get_by_text("was changed elsewhere").wait_for()
    page.get_by_role("button", name="Reload").click()
    page.locator("tr[data-ride='e2e renamed elsewhere']").wait_for()
    page.once("dialog", lambda dlg: dlg.accept())
    page.locator("tr[data-ride='e2e renamed elsewhere']").get_by_role("button", name="Delete").click()
    page.locator("tr[data-ride='e2e renamed elsewhere']").wait_for(state="detached")
    page.get_by_label("New from sample").select_option("sailboat_swell")
    page.get_by_role("table", name="Keyframes").wait_for()
    page.get_by_test_id("ride-name").filter(has_text="sailboat_swell").wait_for()


def test_workspace_map_in_3d(page, web):
    sign_in(page, web)
    page.get_by_role("link", name="williams2007").click()
    page.get_by_role("button", name="Workspace…").click()
    page.get_by_label("workspace grid").fill("14")
    page.get_by_role("button", name="Map").click()
    page.get_by_text("m³ feasible").wait_for(timeout=60_000)
    assert page.get_by_label("show in 3-D").is_checked()
    assert page.evaluate("() => window.__vssScene.voxelCount") > 0
    page.wait_for_selector("[data-testid=readout][data-feasible=true]")
