import { useEffect, useMemo, useRef, useState } from "preact/hooks";
import { FeasibilityMap, Probe } from "../analysis";
import type { Api, RigSummary } from "../api";
import { estimateTimeline, isMotion, plannedTimeline, poseAt, shapeError, type Keyframe, type RideDoc } from "../ride";
import { dumpRide, parseRide, TextError } from "../rideText";
import { EditorStore, Playback, type LoadedTrack } from "../store";
import { closestTime, indexAt } from "../track";
import { navigate } from "./App";
import { CompilePanel } from "./CompilePanel";
import { download, pickFile, useEmitter } from "./hooks";
import { KeyframeTable } from "./KeyframeTable";
import type { Limit, PlotSet, PlotSpec } from "./Plots";
import { AXIS_COLORS, CABLE_COLORS } from "./colors";
import type { Scene } from "./Scene";
import { SceneView } from "./SceneView";
import { Settings } from "./Settings";
import { SourceView } from "./SourceView";
import { Timeline, type TimelineData } from "./Timeline";
import { toast } from "./toast";

declare global {
  interface Window { __vss?: Record<string, unknown> }
}

export function Editor({ api, id }: { api: Api; id: string }) {
  const [loadErr, setLoadErr] = useState("");
  const store = useMemo(() => {
    const s = new EditorStore(api, id);
    s.load().catch((e) => setLoadErr((e as Error).message)); // at once, not after the first render
    return s;
  }, [api, id]);
  const playback = useMemo(() => new Playback(), [store]);
  const probe = useMemo(() => new Probe(api), [api]);
  const feas = useMemo(() => new FeasibilityMap(api), [api]);
  useEmitter(store);
  useEmitter(playback); // play / pause / duration (not the playhead: its views are drawn by tickers)
  const [tab, setTab] = useState<"table" | "source" | "settings">("table");
  const [rigs, setRigs] = useState<RigSummary[]>([]);
  const scene = useRef<Scene | null>(null);
  const plotsRoot = useRef<HTMLDivElement>(null);
  const plots = useRef<PlotSet | null>(null);
  const timeLabel = useRef<HTMLSpanElement>(null);
  const scrub = useRef<HTMLInputElement>(null);
  const dragging = useRef(false);

  useEffect(() => {
    api.listRigs().then((r) => setRigs(r.data)).catch(() => undefined);
    window.__vss = { store, playback, probe, plots: () => plots.current, scene: () => scene.current };
    return () => { playback.pause(); store.dispose(); };
  }, [store]);

  const doc = store.doc;
  const rigRef = doc.rig ?? "williams2007";
  const margin = Number((doc.planning as { tension_margin_N?: number } | undefined)?.tension_margin_N ?? 5);
  const sel = store.selected;
  const selItem = sel !== null ? doc.keyframes[sel] : undefined;
  const ghostPose = selItem ? (isMotion(selItem) ? poseAt(doc.keyframes, sel! - 1) : (selItem as Keyframe).pose) : null;
  const poseKey = ghostPose ? ghostPose.join(",") : "";
  useEffect(() => playback.subscribe(() => scene.current?.setPlaying(playback.playing)), [playback]);
  useEffect(() => { probe.request(rigRef, ghostPose && ghostPose.every(Number.isFinite) ? ghostPose : null, margin); }, [poseKey, rigRef, margin]);

  // ------------------------------------------------------------ the track: plots, path, playback
  const phase = store.compileState.phase; // the plots' code fetched while a compile runs: ready when its track is
  useEffect(() => { if (phase === "saving" || phase === "queued" || phase === "running") void import("./Plots"); }, [phase]);
  const track = store.track;
  useEffect(() => {
    if (!track || !plotsRoot.current) return;
    let gone = false;
    let onResize: (() => void) | null = null;
    void import("./Plots").then(({ PlotSet }) => {
      if (gone || !plotsRoot.current) return;
      onResize = buildPlots(track, new PlotSet(plotsRoot.current));
    });
    return () => { gone = true; if (onResize) removeEventListener("resize", onResize); };
  }, [track]);
  const buildPlots = (track: LoadedTrack, ps: PlotSet) => {
    const t0 = performance.now();
    plots.current?.destroy();
    plots.current = ps;
    ps.onSeek = (t) => playback.seek(t);
    ps.onHover = (t) => { if (!playback.playing) showTrackAt(track, t ?? playback.time); };
    ps.set(plotSpecs(track), track.track.t[track.track.n - 1] ?? 0);
    playback.setDuration(track.track.t[track.track.n - 1] ?? 0);
    const tr = track.track;
    const stride = Math.max(1, Math.ceil(tr.n / 1200));
    const m = Math.ceil(tr.n / stride);
    const xyz = new Float32Array(m * 3);
    for (let j = 0; j < m; j++) { const k = Math.min(tr.n - 1, j * stride); xyz[3 * j] = tr.pos[0][k]; xyz[3 * j + 1] = tr.pos[1][k]; xyz[3 * j + 2] = tr.pos[2][k]; }
    pathRef.current = xyz;
    playback.seek(Math.min(playback.time, playback.duration));
    track.timings.ready_ms += performance.now() - t0;
    window.__vss = { ...(window.__vss ?? {}), plotsReadyAt: performance.now(), plotsMs: performance.now() - t0 };
    requestAnimationFrame(() => requestAnimationFrame(() => { window.__vss = { ...(window.__vss ?? {}), plotsDrawnAt: performance.now() }; }));
    const onResize = () => ps.resize();
    addEventListener("resize", onResize);
    return onResize;
  };
  const pathRef = useRef<Float32Array | null>(null);
  useEffect(() => {
    const kps = doc.keyframes.filter((k) => !isMotion(k)).map((k) => (k as Keyframe).pose);
    const selPose = sel !== null && selItem && !isMotion(selItem) ? doc.keyframes.slice(0, sel).filter((k) => !isMotion(k)).length : null;
    scene.current?.setPath(track ? pathRef.current : null, kps, selPose);
  });

  const showTrackAt = (lt: LoadedTrack, t: number) => {
    const s = scene.current;
    if (!s) return;
    const tr = lt.track;
    const k = indexAt(tr, t);
    const ten = new Array(tr.nCables);
    for (let i = 0; i < tr.nCables; i++) ten[i] = tr.tension[i][k];
    const lim = lt.limits;
    s.setTrackPose([tr.pos[0][k], tr.pos[1][k], tr.pos[2][k]], [tr.quat[0][k], tr.quat[1][k], tr.quat[2][k], tr.quat[3][k]], ten, lim.tension_min_N ?? 0, lim.tension_max_N ?? 1, true);
  };
  // While playing, the 3-D view draws every frame; the page's other moving parts (plot playheads,
  // the plots' cursors and legends, the timeline's playhead, the clock and the slider) take turns,
  // one group per frame (each ~15 Hz): with software compositing every DOM change repaints.
  useEffect(() => playback.onTick((t) => {
    const playing = playback.playing;
    const turn = playing ? playback.frames % 4 : -1;
    if (playing && playback.lastFrameMs > 0) scene.current?.frameTook(playback.lastFrameMs);
    if (store.track) {
      showTrackAt(store.track, t);
      if (turn === 0 || turn < 0) plots.current?.movePlayheads(t);
      if (turn === 2 || turn < 0) plots.current?.moveCursor(t);
    }
    if (turn === 3 || turn < 0) {
      if (timeLabel.current) timeLabel.current.textContent = `${t.toFixed(3)} / ${playback.duration.toFixed(3)} s`;
      if (scrub.current && document.activeElement !== scrub.current) scrub.current.value = String(t);
    }
  }), [playback, store]);

  // ------------------------------------------------------------ timeline
  const timeline: TimelineData = useMemo(() => {
    const segs = store.plannedSegments;
    if (segs && track) {
      const p = plannedTimeline(doc, segs, (i, a, b) => {
        const it = doc.keyframes[i];
        return isMotion(it) ? null : closestTime(track.track, it.pose, a, b);
      });
      return { ...p, planned: true };
    }
    if (segs) return { ...plannedTimeline(doc, segs), planned: true };
    return { ...estimateTimeline(doc, store.rig?.homePose), planned: false };
  }, [store.version, track]);

  // ------------------------------------------------------------ keyboard
  useEffect(() => {
    const on = (e: KeyboardEvent) => {
      const mod = e.ctrlKey || e.metaKey;
      const k = e.key;
      if (mod && (k === "z" || k === "Z") && !e.shiftKey) { e.preventDefault(); store.undo(); return; }
      if (mod && ((k === "z" || k === "Z") && e.shiftKey || k === "y" || k === "Y")) { e.preventDefault(); store.redo(); return; }
      if (mod && (k === "s" || k === "S")) { e.preventDefault(); void store.save().then((ok) => ok && toast("Saved")); return; }
      if (mod && k === "Enter") { e.preventDefault(); void store.compile(); return; }
      const t = e.target as HTMLElement;
      if (t && (t.tagName === "INPUT" || t.tagName === "TEXTAREA" || t.tagName === "SELECT" || t.isContentEditable)) return;
      if (mod) return;
      const n = store.doc.keyframes.length;
      const s = store.selected;
      if (k === " ") { e.preventDefault(); playback.toggle(); }
      else if (k === "ArrowLeft" || k === "ArrowRight") { e.preventDefault(); playback.seek(playback.time + (k === "ArrowLeft" ? -1 : 1) * (e.shiftKey ? 1 : 0.1)); }
      else if (k === "Home") { e.preventDefault(); playback.seek(0); }
      else if (k === "End") { e.preventDefault(); playback.seek(playback.duration); }
      else if (e.altKey && (k === "ArrowUp" || k === "ArrowDown") && s !== null) {
        e.preventDefault();
        const j = s + (k === "ArrowUp" ? -1 : 1);
        if (j >= 0 && j < n) { store.edit((d) => { const [x] = d.keyframes.splice(s, 1); d.keyframes.splice(j, 0, x); }); store.select(j); }
      }
      else if (k === "ArrowUp" || k === "k" || k === "K") { e.preventDefault(); store.select(s === null ? 0 : Math.max(0, s - 1)); }
      else if (k === "ArrowDown" || k === "j" || k === "J") { e.preventDefault(); store.select(s === null ? 0 : Math.min(n - 1, s + 1)); }
      else if ((k === "Delete" || k === "Backspace") && s !== null && n > 1) { e.preventDefault(); store.edit((d) => { d.keyframes.splice(s, 1); }); store.select(Math.min(s, n - 2)); }
      else if ((k === "Insert" || k === "n" || k === "N") && n > 0) {
        e.preventDefault();
        const at = s ?? n - 1;
        store.edit((d) => { const p = poseAt(d.keyframes, at); d.keyframes.splice(at + 1, 0, { pose: [Math.round((p[0] + 0.1) * 1e4) / 1e4, p[1], p[2], p[3], p[4], p[5]] }); });
        store.select(at + 1);
      }
    };
    addEventListener("keydown", on);
    return () => removeEventListener("keydown", on);
  }, [store, playback]);

  const importFile = async () => {
    const f = await pickFile(".yaml,.yml,.json");
    if (!f) return;
    try {
      const d = parseRide(f.text);
      const shape = shapeError(d);
      if (shape) throw new Error(shape);
      store.replaceDoc(d);
      toast(`Imported ${f.name} (undo with Ctrl+Z; not saved yet)`);
    }
    catch (e) { store.banner = { kind: "error", text: `${f.name}: ${e instanceof TextError && e.line ? `line ${e.line}: ` : ""}${(e as Error).message}` }; store.emit(); }
  };
  const exportFile = (fmt: "yaml" | "json") => download(`${doc.name || "ride"}.${fmt}`, dumpRide(doc, fmt), fmt === "json" ? "application/json" : "application/yaml");

  const onGhostMove = (pose: number[]) => {
    const i = store.selected;
    if (i === null || isMotion(store.doc.keyframes[i])) return;
    store.edit((d) => { (d.keyframes[i] as Keyframe).pose = pose; }, `gizmo:${i}`);
  };

  if (loadErr) return <div class="card"><div class="banner error" role="alert">Could not open the ride: {loadErr}</div><a href="#/">Back to the library</a></div>;
  const cs = store.compileState;
  const busy = cs.phase === "saving" || cs.phase === "queued" || cs.phase === "running";
  const errCount = store.clientErrors.length;
  return (
    <div class="editor">
      <div class="toolbar">
        <button class="small" onClick={() => navigate("#/")}>← Library</button>
        <span class="name" data-testid="ride-name">{doc.name || "…"}</span>
        <span class="muted">revision {store.revision || "…"}</span>
        {store.dirty && <span class="dirty" data-testid="dirty">● unsaved changes (kept as a draft in this browser)</span>}
        {errCount > 0 && <span class="bad">{errCount} error{errCount > 1 ? "s" : ""}</span>}
        <span class="spacer" />
        <button onClick={() => store.undo()} disabled={!store.history.canUndo} title="Undo (Ctrl+Z)">Undo</button>
        <button onClick={() => store.redo()} disabled={!store.history.canRedo} title="Redo (Ctrl+Shift+Z)">Redo</button>
        <button onClick={importFile} title="Replace the document with a ride file (undoable)">Import…</button>
        <button onClick={() => exportFile("yaml")}>Export YAML</button>
        <button onClick={() => exportFile("json")}>Export JSON</button>
        <button onClick={() => void store.save().then((ok) => ok && toast("Saved"))} disabled={store.saving || (!store.dirty && !store.conflict)} title="Save (Ctrl+S)">{store.saving ? "Saving…" : "Save"}</button>
        <button class="primary" onClick={() => void store.compile()} disabled={busy} title="Save if needed, then compile (Ctrl+Enter)">Compile</button>
        <div style={{ flexBasis: "100%", height: 0 }} />
        <div style={{ flex: 1 }}>
          {store.conflict && (
            <div class="banner conflict" role="alert" data-testid="conflict">
              <span>{store.conflict.message}</span><span class="spacer" />
              <button class="small primary" onClick={() => void store.reload()}>Reload (discard my changes)</button>
              <button class="small" onClick={() => { store.conflict = null; store.emit(); }}>Keep editing</button>
            </div>
          )}
          {store.draft && (
            <div class="banner info" data-testid="draft">
              <span>An unsaved draft of this ride from {new Date(store.draft.savedAt).toLocaleString()} is kept in this browser{store.draft.baseRevision !== store.revision ? ` (it was based on revision ${store.draft.baseRevision}; the ride is now at ${store.revision})` : ""}.</span>
              <span class="spacer" />
              <button class="small primary" onClick={() => store.restoreDraft()}>Restore draft</button>
              <button class="small" onClick={() => store.discardDraft()}>Discard</button>
            </div>
          )}
          {store.banner && (
            <div class={`banner ${store.banner.kind}`} role={store.banner.kind === "error" ? "alert" : "status"} data-testid="banner">
              <span>{store.banner.text}</span><span class="spacer" />
              <button class="small" onClick={() => { store.banner = null; store.emit(); }}>×</button>
            </div>
          )}
          {store.rigError && <div class="banner error">{store.rigError}</div>}
        </div>
      </div>
      <div class="left">
        <div class="card">
          <div class="tabs" role="tablist">
            <button role="tab" class={tab === "table" ? "active" : ""} onClick={() => setTab("table")}>Keyframes</button>
            <button role="tab" class={tab === "source" ? "active" : ""} onClick={() => setTab("source")}>Source</button>
            <button role="tab" class={tab === "settings" ? "active" : ""} onClick={() => setTab("settings")}>Ride settings</button>
          </div>
          {tab === "table" && <KeyframeTable store={store} feas={feas} margin={margin} />}
          {tab === "source" && <SourceView store={store} />}
          {tab === "settings" && <Settings store={store} rigs={rigs} />}
        </div>
      </div>
      <div class="view3d">
        <SceneView
          api={api} rig={store.rig} rigRef={rigRef} defaultMargin={margin}
          ghost={{
            pose: ghostPose, editable: !!selItem && !isMotion(selItem), probe,
            label: sel === null ? "" : selItem && isMotion(selItem) ? `Motion ${sel}: starts here` : `Keyframe ${sel}`,
          }}
          onScene={(s) => { scene.current = s; if (s && store.track) showTrackAt(store.track, playback.time); }}
          onGhostMove={onGhostMove}
          onGhostDrag={(d) => { dragging.current = d; if (!d) store.history.seal(); }}
          trackInfo={track ? <div class="muted">track r{track.revision} at the playhead · ghost: selected keyframe</div> : <div class="muted">compile to play the track</div>}
        />
      </div>
      <section class="card timeline-card" aria-label="Timeline and playback">
        <Timeline store={store} playback={playback} data={timeline} hasTrack={!!track} />
        <div class="transport">
          <button class="small" onClick={() => playback.toggle()} disabled={!track} aria-label={playback.playing ? "Pause" : "Play"} title="Play / pause (Space)">{playback.playing ? "❚❚ Pause" : "▶ Play"}</button>
          <input ref={scrub} type="range" aria-label="Scrub" min={0} max={playback.duration || 1} step={0.001} value={playback.time} disabled={!track}
                 onInput={(e) => playback.seek(Number((e.target as HTMLInputElement).value))} />
          <span ref={timeLabel} class="mono" data-testid="time">{playback.time.toFixed(3)} / {playback.duration.toFixed(3)} s</span>
          <select aria-label="Playback speed" value={String(playback.speed)} onChange={(e) => { playback.speed = Number((e.target as HTMLSelectElement).value); playback.emit(); }}>
            {[0.1, 0.25, 0.5, 1, 2, 4].map((s) => <option key={s} value={String(s)}>{s}×</option>)}
          </select>
        </div>
      </section>
      <CompilePanel store={store} />
      <section class="card plots-card" aria-label="Plots">
        <div class="row"><h2 style={{ margin: 0 }}>Plots</h2><span class="muted">drag to zoom · double-click to reset · click to seek · min/max-decimated to the pixel width from the full-rate track</span></div>
        {!track && <p class="muted">{store.trackLoading ? "Loading the track…" : "Compile to plot the cable lengths, speeds, tensions, rider G and MSDV."}</p>}
        <div class="plots" ref={plotsRoot} data-testid="plots" />
      </section>
    </div>
  );
}

function plotSpecs(lt: LoadedTrack): PlotSpec[] {
  const tr = lt.track;
  const L = lt.limits;
  const names = JSON.parse(tr.meta.cable_names ?? "null") ?? Array.from({ length: tr.nCables }, (_, i) => `cable_${i + 1}`);
  const red = "#cf222e";
  const lim = (v: number | null | undefined, label: string, color = red): Limit[] => (typeof v === "number" ? [{ value: v, label, color }] : []);
  const env = (lt.rig.doc.safety?.envelope ?? {}) as Record<string, { max: number[][]; min: number[][] }>;
  const gLimits: Limit[] = [];
  ["x", "y", "z"].forEach((ax, i) => {
    const e = env[ax];
    if (!e) return;
    for (const side of ["max", "min"] as const) {
      for (const [d, g] of e[side]) {
        if (d === 0) gLimits.push({ value: g, label: `G${ax} ${side === "max" ? "≤" : "≥"} ${g} g`, color: AXIS_COLORS[i], dash: [6, 3] });
      }
    }
  });
  const msdvMax = lt.rig.doc.safety?.msdv_max_m_s15;
  return [
    { id: "lengths", title: "Cable lengths", unit: "m", x: tr.t, ys: tr.length, names, colors: CABLE_COLORS, includeLimits: false,
      limits: [...lim(L.length_min_m, "length min"), ...lim(L.length_max_m, "length max")], note: `range ${L.length_min_m ?? "?"}–${L.length_max_m ?? "?"} m` },
    { id: "speeds", title: "Cable speeds", unit: "m/s", x: tr.t, ys: tr.speed, names, colors: CABLE_COLORS, includeLimits: true,
      limits: typeof L.cable_speed_max_m_s === "number" ? [{ value: L.cable_speed_max_m_s, label: "speed limit", color: red }, { value: -L.cable_speed_max_m_s, label: "speed limit", color: red }] : [] },
    { id: "tensions", title: "Cable tensions", unit: "N", x: tr.t, ys: tr.tension, names, colors: CABLE_COLORS, includeLimits: true,
      limits: [...lim(L.tension_min_N, "t_min"), ...lim(L.tension_max_N, "t_max")] },
    { id: "riderG", title: "Rider G (rider frame)", unit: "g", x: tr.t, ys: lt.riderG, names: ["Gx", "Gy", "Gz"], colors: AXIS_COLORS, includeLimits: true, limits: gLimits },
    { id: "msdv", title: "Motion-sickness dose (ISO 2631-1, Wf)", unit: "m/s^1.5", x: lt.msdvT, ys: lt.msdv, names: ["MSDV x", "MSDV y", "MSDV z"], colors: AXIS_COLORS, includeLimits: false,
      limits: lim(msdvMax, `limit ${msdvMax}`), note: typeof msdvMax === "number" ? `limit ${msdvMax} per axis` : "" },
  ];
}

export type { RideDoc };
