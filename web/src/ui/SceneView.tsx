import { useEffect, useRef, useState } from "preact/hooks";
import type { Probe } from "../analysis";
import { useEmitter } from "./hooks";
import type { Api, Job } from "../api";
import type { RigModel } from "../geometry";
import type { Scene, WorkspaceVoxels } from "./Scene";

/** Unpack the workspace job's feasible mask (base64 of numpy.packbits, MSB first, C order x, y, z). */
export function unpackMask(b64: string, n: number): Uint8Array {
  const bin = atob(b64);
  const out = new Uint8Array(n);
  for (let i = 0; i < n; i++) out[i] = (bin.charCodeAt(i >> 3) >> (7 - (i & 7))) & 1;
  return out;
}

export function voxelsFromJob(job: Job): WorkspaceVoxels | null {
  const r = job.report as { bounds_m?: number[][]; grid?: number[]; feasible_mask?: { data: string }; feasible_extent_m?: number[][] | null } | null;
  if (!r?.bounds_m || !r.grid) return null;
  const n = r.grid[0] * r.grid[1] * r.grid[2];
  return { bounds: r.bounds_m, grid: r.grid, feasible: r.feasible_mask?.data ? unpackMask(r.feasible_mask.data, n) : null, extent: r.feasible_extent_m ?? null };
}

export interface GhostState {
  pose: number[] | null;
  editable: boolean;
  probe: Probe; // the pose's statics from the service
  label: string;
}

/** The 3-D panel: the Scene plus its overlays (ghost readout, gizmo modes, legend, workspace). */
export function SceneView(props: {
  api: Api;
  rig: RigModel | null;
  rigRef: string;
  ghost: GhostState;
  onScene: (s: Scene | null) => void;
  onGhostMove?: (pose: number[]) => void;
  onGhostDrag?: (dragging: boolean) => void;
  trackInfo?: preact.ComponentChildren;
  defaultMargin: number;
}) {
  const box = useRef<HTMLDivElement>(null);
  const scene = useRef<Scene | null>(null);
  const [mode, setMode] = useState<"translate" | "rotate">("translate");
  const cb = useRef(props);
  cb.current = props;

  const [ready, setReady] = useState(false);
  useEffect(() => {
    // three.js loads after the first paint (its own chunk): the table and the API calls go first
    let s: Scene | null = null;
    let gone = false;
    void import("./Scene").then(({ Scene }) => {
      if (gone || !box.current) return;
      performance.mark("vss:three-loaded");
      s = new Scene(box.current);
      performance.mark("vss:scene-created");
      scene.current = s;
      s.onGhostMove = (p) => cb.current.onGhostMove?.(p);
      s.onGhostDrag = (d) => cb.current.onGhostDrag?.(d);
      cb.current.onScene(s);
      (window as unknown as { __vssScene: Scene }).__vssScene = s;
      setReady(true);
    });
    const key = (e: KeyboardEvent) => {
      if (!s) return;
      const t = e.target as HTMLElement;
      if (t && (t.tagName === "INPUT" || t.tagName === "TEXTAREA" || t.tagName === "SELECT") || e.ctrlKey || e.metaKey || e.altKey) return;
      if (e.key === "w" || e.key === "W") { setMode("translate"); }
      else if (e.key === "e" || e.key === "E") { setMode("rotate"); }
      else if (e.key === "f" || e.key === "F") { s.frame(); }
    };
    addEventListener("keydown", key);
    return () => { gone = true; removeEventListener("keydown", key); if (s) { cb.current.onScene(null); s.dispose(); } scene.current = null; };
  }, []);
  useEffect(() => { if (props.rig) { scene.current?.setRig(props.rig); scene.current?.frame(); } }, [props.rig, ready]);
  useEffect(() => { scene.current?.setGizmoMode(mode); }, [mode, ready]);

  const g = props.ghost;
  useEmitter(g.probe);
  const st = g.probe.result;
  const lim = props.rig?.limits;
  const tmin = lim?.tension_min_N ?? 0, tmax = lim?.tension_max_N ?? 1;
  useEffect(() => {
    const s = scene.current;
    if (!s || !props.rig) return;
    const same = st && g.pose && st.pose.every((v, i) => Math.abs(v - g.pose![i]) < 1e-9);
    s.setGhost(g.pose, same ? st!.tensions : null, same ? st!.feasible : null, tmin, tmax, g.editable);
  });

  const infeasible = st && !st.feasible;
  return (
    <div class="card" style={{ height: "100%" }}>
      <div ref={box} style={{ position: "absolute", inset: 0 }} />
      <div class="overlay tl row" style={{ gap: "4px" }}>
        <button class={`small ${mode === "translate" ? "primary" : ""}`} onClick={() => setMode("translate")} title="Gizmo: move (W)">Move <kbd>W</kbd></button>
        <button class={`small ${mode === "rotate" ? "primary" : ""}`} onClick={() => setMode("rotate")} title="Gizmo: rotate (E)">Rotate <kbd>E</kbd></button>
        <button class="small" onClick={() => scene.current?.frame()} title="Frame the rig (F)">Frame <kbd>F</kbd></button>
      </div>
      {g.pose && (
        <div class={`overlay tr readout ${infeasible ? "infeasible" : ""}`} data-testid="readout" data-feasible={st ? String(st.feasible) : ""}>
          <div class="row"><b>{g.label}</b><span class="spacer" />{g.probe.pending && <span class="muted">…</span>}</div>
          {st ? (
            <>
              <div class={st.feasible ? "ok" : "bad"} data-testid="margin">
                {st.feasible
                  ? `Static tension margin ${st.margin.toFixed(1)} N (needs ${st.required} N)`
                  : !st.lengthsInRange ? "Outside the feasible workspace: a cable length is out of range"
                  : `Outside the feasible workspace: margin ${st.margin.toFixed(1)} N < ${st.required} N`}
              </div>
              <table>
                <thead><tr><td class="muted">cable</td><td class="muted">length m</td><td class="muted">tension N</td></tr></thead>
                <tbody>
                  {st.lengths.map((L, i) => (
                    <tr key={i}>
                      <td>{i + 1}</td>
                      <td class={lim && ((lim.length_min_m !== null && L < lim.length_min_m) || (lim.length_max_m !== null && L > lim.length_max_m)) ? "bad" : ""}>{L.toFixed(4)}</td>
                      <td class={st.tensions[i] < tmin || st.tensions[i] > tmax ? "bad" : ""}>{st.tensions[i].toFixed(1)}</td>
                    </tr>
                  ))}
                </tbody>
              </table>
            </>
          ) : <div class="muted">computing statics…</div>}
          {g.editable && <div class="muted" style={{ marginTop: "4px" }}>drag the gizmo to move the keyframe</div>}
        </div>
      )}
      <div class="overlay bl">
        {props.trackInfo}
        <div><span class="legend-bar" /> <span class="muted">tension {tmin.toFixed(0)} … {tmax.toFixed(0)} N</span> <span class="swatch" style={{ background: "#e61ad9" }} /><span class="muted">out of range</span></div>
      </div>
      <WorkspacePanel api={props.api} rigRef={props.rigRef} scene={scene} orientation={g.pose ? g.pose.slice(3) : [0, 0, 0]} margin={props.defaultMargin} />
    </div>
  );
}

function WorkspacePanel({ api, rigRef, scene, orientation, margin }: { api: Api; rigRef: string; scene: { current: Scene | null }; orientation: number[]; margin: number }) {
  const [open, setOpen] = useState(false);
  const [grid, setGrid] = useState("24");
  const [accel, setAccel] = useState("0");
  const [job, setJob] = useState<Job | null>(null);
  const [err, setErr] = useState("");
  const [shown, setShown] = useState(false);
  const [plot, setPlot] = useState<string | null>(null);
  const run = async () => {
    setErr("");
    setJob(null);
    try {
      const body = { grid: Number(grid), accel_m_s2: Number(accel), margin_N: margin, orientation_deg: orientation.map((v) => Math.round(v * 100) / 100) };
      const r = await api.workspace(rigRef, body);
      const j = await api.waitJob(r.data.id, setJob);
      setJob(j);
      if (j.state !== "succeeded") { setErr(j.error?.message ?? j.state); return; }
      const vox = voxelsFromJob(j);
      scene.current?.setWorkspace(vox);
      setShown(true);
      if (j.plot_url) {
        const res = await fetch(j.plot_url, { headers: api.headers() });
        if (res.ok) setPlot(URL.createObjectURL(await res.blob()));
      }
    } catch (e) {
      setErr((e as Error).message);
    }
  };
  const rep = job?.report as { volume_m3?: number; feasible_fraction?: number; feasible_mask?: unknown } | null;
  return (
    <div class="overlay br" style={{ maxWidth: "320px" }}>
      {!open ? <button class="small" onClick={() => setOpen(true)}>Workspace…</button> : (
        <div>
          <div class="row"><b>Workspace map</b><span class="spacer" /><button class="small" onClick={() => setOpen(false)}>×</button></div>
          <div class="muted">at α β γ = {orientation.map((v) => v.toFixed(1)).join(", ")}° (the selected keyframe's), margin {margin} N</div>
          <div class="row">
            <label>grid <input type="text" aria-label="workspace grid" style={{ width: "44px" }} value={grid} onInput={(e) => setGrid((e.target as HTMLInputElement).value)} /></label>
            <label>|a| ≤ <input type="text" aria-label="workspace acceleration" style={{ width: "44px" }} value={accel} onInput={(e) => setAccel((e.target as HTMLInputElement).value)} /> m/s²</label>
            <button class="small primary" onClick={run} disabled={!!job && (job.state === "queued" || job.state === "running")}>Map</button>
          </div>
          {job && (job.state === "queued" || job.state === "running") && <div><progress max={1} value={job.progress} /> <span class="mono">{job.stage}</span></div>}
          {job?.state === "succeeded" && rep && (
            <div>
              <div>{rep.volume_m3?.toFixed(2)} m³ feasible ({((rep.feasible_fraction ?? 0) * 100).toFixed(0)} % of the box){rep.feasible_mask ? "" : " · extent only (no cell mask in this job)"}</div>
              <label><input type="checkbox" checked={shown} onChange={(e) => { const on = (e.target as HTMLInputElement).checked; setShown(on); scene.current?.setWorkspace(on ? voxelsFromJob(job) : null); }} /> show in 3-D</label>
              {plot && <> · <a href={plot} target="_blank" rel="noreferrer">slices (PNG)</a></>}
            </div>
          )}
          {err && <div class="bad">{err}</div>}
        </div>
      )}
    </div>
  );
}
