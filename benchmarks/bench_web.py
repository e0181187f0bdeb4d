"""The authoring tool in headless Chromium against a real `vss serve` (loopback, fresh SQLite):

    python benchmarks/bench_web.py [--rate 1000] [--play 5] [--runs 3]

Prints, for the 180 s benchmark ride of bench_compile.py (60 keyframes, 1 kHz, ~50 MB track):
- first paint of the editor (first contentful paint, and the keyframe table rendered) [ms];
- clicking Compile → the job's success seen → plots drawn [s], with the track's download and
  decode times (aim: plots within 1 s of the job's success);
- the frame rate of 3-D playback at 1× (aim: 60 fps), frames drawn by the 3-D view per second;
- the bundle's size.
Needs Debian's chromium and the playwright package (the test extra). Figures, not assertions.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))
sys.path.insert(0, str(ROOT))


def chromium_cpu_s() -> dict[str, float]:
    """CPU seconds (user + system) used so far by this benchmark's Chromium processes (the
    browser started with this module's flags and its children), by process type: the machine's
    load changes wall times, not this."""
    import re

    tick = os.sysconf("SC_CLK_TCK")
    out: dict[str, float] = {}
    for d in Path("/proc").iterdir():
        if not d.name.isdigit():
            continue
        try:
            cmd = (d / "cmdline").read_bytes()  # children rewrite theirs as one space-separated string
            if b"chromium" not in cmd:
                continue
            m = re.search(rb"--type=([\w-]+)", cmd)
            if m is None and b"--disable-default-apps" not in cmd:
                continue
            if m is not None and not _ours(d):
                continue
            f = (d / "stat").read_text().rsplit(")", 1)[1].split()
            kind = m.group(1).decode() if m else "browser"
            out[kind] = out.get(kind, 0.0) + (int(f[11]) + int(f[12])) / tick
        except (OSError, IndexError, ValueError):
            continue
    return out


_OURS: set[int] = set()


def _ours(d: Path) -> bool:
    """A Chromium child whose browser process is this benchmark's."""
    try:
        ppid = int((d / "stat").read_text().rsplit(")", 1)[1].split()[1])
    except (OSError, ValueError, IndexError):
        return False
    return ppid in _OURS or _ours_browser(ppid)


def _ours_browser(pid: int) -> bool:
    try:
        cmd = Path(f"/proc/{pid}/cmdline").read_bytes()
    except OSError:
        return False
    if b"--disable-default-apps" in cmd and b"--type=" not in cmd and b"chromium" in cmd:
        _OURS.add(pid)
        return True
    try:
        ppid = int(Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[1])
    except (OSError, ValueError, IndexError):
        return False
    return ppid > 1 and _ours_browser(ppid)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--rate", type=float, default=1000.0)
    ap.add_argument("--play", type=float, default=5.0, help="seconds of playback to measure the frame rate over")
    ap.add_argument("--runs", type=int, default=3, help="first-paint measurements")
    args = ap.parse_args()

    from playwright.sync_api import sync_playwright

    from bench_compile import make_ride
    from tests.web.conftest import CHROMIUM_ARGS, start_server, stop_server

    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    if not chromium:
        sys.exit("bench_web: Debian's chromium is not installed (apt-get install chromium)")
    bundle = sum(f.stat().st_size for f in (ROOT / "api" / "webapp").rglob("*") if f.is_file())
    with tempfile.TemporaryDirectory() as tmp:
        srv = start_server(Path(tmp), VSS_LOAD_SAMPLE_RIDES="false")
        try:
            with srv.client() as c:
                ride_id = c.post("/v1/rides", json=make_ride(args.rate)).json()["id"]
            with sync_playwright() as pw:
                browser = pw.chromium.launch(executable_path=chromium, args=CHROMIUM_ARGS, headless=True)
                ctx = browser.new_context(viewport={"width": 1440, "height": 1000})
                ctx.add_init_script(f"sessionStorage.setItem('vss.apiKey', {json.dumps(srv.key)})")
                fcp, ready = [], []
                for _ in range(args.runs):
                    pg = ctx.new_page()
                    pg.goto(f"{srv.url}/#/ride/{ride_id}")
                    pg.get_by_role("table", name="Keyframes").locator("tbody tr").first.wait_for()
                    pg.wait_for_function("() => performance.getEntriesByName('vss:table').length > 0")
                    t = pg.evaluate("""() => ({fcp: (performance.getEntriesByName('first-contentful-paint')[0] || {}).startTime,
                                              ready: performance.getEntriesByName('vss:table')[0].startTime})""")
                    fcp.append(t["fcp"])
                    ready.append(t["ready"])
                    pg.close()
                pg = ctx.new_page()
                errors = []
                pg.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
                pg.goto(f"{srv.url}/#/ride/{ride_id}")
                pg.get_by_role("table", name="Keyframes").locator("tbody tr").first.wait_for()
                pg.wait_for_function("() => window.__vss && window.__vss.store.revision > 0")
                pg.evaluate("() => { window.__clickAt = performance.now(); }")
                cpu_click = chromium_cpu_s()
                pg.get_by_role("button", name="Compile", exact=True).click()
                pg.wait_for_selector("[data-testid=verified], [data-testid=compile-failed]", timeout=600_000)
                if pg.get_by_test_id("compile-failed").count():
                    sys.exit("bench_web: the compile failed: " + pg.get_by_test_id("compile-error").inner_text())
                pg.wait_for_function("() => window.__vss.plotsDrawnAt", timeout=120_000)
                cpu_drawn = chromium_cpu_s()
                m = pg.evaluate("""() => { const s = window.__vss.store; const tr = s.track;
                    return {click: window.__clickAt, verified: s.compileState.verifiedAt, drawn: window.__vss.plotsDrawnAt,
                            timings: tr.timings, bytes: tr.bytes, samples: tr.track.n, plotsMs: window.__vss.plotsMs}; }""")
                # playback at 1x: frames of the playback clock and renders of the 3-D view
                pg.locator("h2", has_text="Plots").click()
                pg.evaluate("() => window.__vss.playback.seek(0)")
                f0 = pg.evaluate("() => [window.__vss.playback.frames, window.__vssScene.renders, performance.now()]")
                cpu0 = chromium_cpu_s()
                pg.keyboard.press("Space")
                time.sleep(args.play)
                f1 = pg.evaluate("() => [window.__vss.playback.frames, window.__vssScene.renders, performance.now(), window.__vss.playback.time]")
                cpu1 = chromium_cpu_s()
                pg.keyboard.press("Space")
                browser.close()
        finally:
            stop_server(srv)
    dt = (f1[2] - f0[2]) / 1000
    load = os.getloadavg()
    ms = statistics.median
    print(f"bench_web: 180 s ride at {args.rate:g} Hz, {m['samples']} samples, track {m['bytes'] / 1e6:.1f} MB; bundle {bundle / 1e6:.2f} MB; "
          f"load average {load[0]:.1f} on {os.cpu_count()} cores at the end")
    print(f"first paint of the editor: first contentful paint {ms(fcp):.0f} ms, keyframe table rendered (mark vss:table) {ms(ready):.0f} ms "
          f"(median of {args.runs}; aim < 1000 ms)")
    print(f"Compile clicked -> job succeeded (seen): {(m['verified'] - m['click']) / 1000:.2f} s (the service's compile)")
    print(f"job succeeded -> plots drawn: {(m['drawn'] - m['verified']) / 1000:.2f} s (aim < 1 s): download {m['timings']['download_ms']:.0f} ms, "
          f"decode {m['timings']['decode_ms']:.0f} ms, worker total {m['timings']['total_ms']:.0f} ms (its start and the reply's delivery: "
          f"{m['timings']['ready_ms'] - m['timings']['total_ms'] - m['plotsMs']:.0f} ms more), plots built {m['plotsMs']:.0f} ms")
    tot = lambda c: sum(c.values())  # noqa: E731
    print(f"Compile clicked -> plots drawn: {(m['drawn'] - m['click']) / 1000:.2f} s; Chromium's CPU over it {tot(cpu_drawn) - tot(cpu_click):.2f} s "
          f"(waiting for the job included)")
    print(f"playback at 1x over {dt:.1f} s: {(f1[0] - f0[0]) / dt:.1f} fps (3-D view {(f1[1] - f0[1]) / dt:.1f} renders/s; aim 60); "
          f"track time advanced {f1[3]:.2f} s")
    frames = max(1, f1[0] - f0[0])
    per = {k: 1000 * (cpu1.get(k, 0.0) - cpu0.get(k, 0.0)) / frames for k in cpu1}
    print(f"  Chromium's CPU per frame {sum(per.values()):.1f} ms ({', '.join(f'{k} {v:.1f}' for k, v in sorted(per.items(), key=lambda kv: -kv[1]) if v >= 0.05)}); "
          f"{100 * (tot(cpu1) - tot(cpu0)) / dt:.0f} % of one core")
    if errors:
        print(f"console errors: {errors[:5]}")


if __name__ == "__main__":
    main()
