import type { SegmentReport } from "../ride";
import type { EditorStore } from "../store";
import { useEmitter } from "./hooks";

const n = (v: unknown, d = 3) => (typeof v === "number" && Number.isFinite(v) ? v.toFixed(d) : "—");

export function CompilePanel({ store }: { store: EditorStore }) {
  useEmitter(store.progress);
  const cs = store.compileState;
  const tr = store.track;
  const running = cs.phase === "saving" || cs.phase === "queued" || cs.phase === "running";
  const summary = cs.summary as { duration_s?: number; samples?: number; segments?: SegmentReport[]; verification?: Record<string, any> } | null;
  const ver = summary?.verification;
  const safety = ver?.safety as { peak_g?: Record<string, number[]>; msdv_m_s15?: Record<string, number> } | undefined;
  const stop = ver?.safe_stop as { max_stop_time_s?: number; at_time_s?: number; max_stop_distance_m?: number } | undefined;
  const stale = cs.phase === "verified" && !store.plannedSegments;
  return (
    <section class="card compile" aria-label="Compile">
      <div class="row">
        <h2 style={{ margin: 0 }}>Compile</h2>
        {cs.phase === "idle" && <span class="muted">Compile plans the timing, checks every limit at the output rate and verifies the track independently.</span>}
        {running && (
          <div class="progress" role="status">
            <progress max={1} value={cs.progress} aria-label="Compile progress" />
            <span class="stage mono" data-stage={cs.stage}>{cs.stage || cs.phase}</span>
            <span class="muted">{Math.round(cs.progress * 100)} %</span>
            {cs.job && <button class="small" onClick={() => store.cancelCompile()}>Cancel</button>}
          </div>
        )}
        {cs.phase === "verified" && <span class="verified" data-testid="verified">verified</span>}
        {cs.phase === "verified" && cs.job?.reused_from && <span class="muted">(the same revision, rig and planner: the earlier verified track)</span>}
        {stale && <span class="muted">· the ride was edited since this compile</span>}
        {(cs.phase === "failed" || cs.phase === "error" || cs.phase === "cancelled") && <span class="failed" data-testid="compile-failed">{cs.phase === "cancelled" ? "cancelled" : "not feasible"}</span>}
        <span class="spacer" />
        {store.trackLoading && <span class="muted">Loading the track: {store.trackLoading.stage} {Math.round(store.trackLoading.fraction * 100)} %</span>}
        {tr && (
          <>
            <a href={tr.url} download={`${tr.fileName}.mcap`} data-sha256={tr.sha256} title={`sha256 ${tr.sha256}`}>Download MCAP</a>
            <span class={tr.sha256 === tr.etag ? "ok" : "bad"} title="the file's sha256 against the service's ETag">{tr.sha256 === tr.etag ? "sha256 = ETag ✓" : "sha256 ≠ ETag"}</span>
            <a href={tr.reportUrl} download={`${tr.fileName}.verification.json`}>Download report</a>
          </>
        )}
      </div>
      {cs.phase === "verified" && summary && (
        <>
          <div class="summary" data-testid="summary">
            <div><b>Duration</b>{n(summary.duration_s, 3)} s · {summary.samples} samples</div>
            <div><b>Longest safe stop</b>{n(stop?.max_stop_time_s, 2)} s at {n(stop?.at_time_s, 2)} s ({n(stop?.max_stop_distance_m, 2)} m farthest)</div>
            <div><b>Peak rider G</b>{safety?.peak_g ? ["x", "y", "z"].map((a) => `${a} ${n(safety.peak_g![a][0], 2)}…${n(safety.peak_g![a][1], 2)}`).join(" · ") : "—"}</div>
            <div><b>MSDV [m/s^1.5]</b>{safety?.msdv_m_s15 ? ["x", "y", "z"].map((a) => `${a} ${n(safety.msdv_m_s15![a], 2)}`).join(" · ") : "—"}</div>
            {tr && <div><b>Track</b>{(tr.bytes / 1e6).toFixed(1)} MB · loaded in {(tr.timings.ready_ms / 1000).toFixed(2)} s</div>}
          </div>
          {summary.segments && (
            <table class="segs" aria-label="Segments">
              <thead><tr><th>segment</th><th>kind</th><th>keyframes</th><th>start s</th><th>duration s</th><th>timing</th><th>ratio to optimum</th><th>stretch</th></tr></thead>
              <tbody>
                {summary.segments.map((s) => (
                  <tr key={s.segment}>
                    <td>{s.segment}</td><td>{s.kind}</td><td>{s.keyframes.join(", ")}</td><td>{n(s.start_s, 3)}</td><td>{n(s.duration_s, 3)}</td>
                    <td>{s.timing}</td><td>{s.ratio_to_optimal ? s.ratio_to_optimal.toFixed(3) : "—"}</td><td>{s.stretch_factor && s.stretch_factor !== 1 ? `×${s.stretch_factor.toFixed(3)}` : ""}</td>
                  </tr>
                ))}
              </tbody>
            </table>
          )}
        </>
      )}
      {(cs.phase === "failed" || cs.phase === "error") && (
        <div class="banner error" role="alert" data-testid="compile-error" style={{ marginTop: "8px", flexDirection: "column", alignItems: "stretch" }}>
          <div>{cs.message}</div>
          {cs.report && (
            <div class="row">
              {typeof cs.report.keyframe === "number" && <button class="small" onClick={() => store.select(cs.report!.keyframe!)}>Show keyframe {cs.report.keyframe}</button>}
              {typeof cs.report.segment === "number" && <span>segment {cs.report.segment}</span>}
              {cs.report.constraint && <span>· {cs.report.constraint}{cs.report.cable ? ` (cable ${cs.report.cable})` : ""}</span>}
              {typeof cs.report.value === "number" && <span>· {n(cs.report.value)} vs limit {n(cs.report.limit as number)}</span>}
              {typeof cs.report.time_s === "number" && <span>· at {n(cs.report.time_s)} s</span>}
              {typeof cs.report.min_feasible_duration_s === "number" && <span>· minimum feasible duration <b>{n(cs.report.min_feasible_duration_s)} s</b></span>}
              <span class="spacer" />
              {cs.fixes.map((f) => <button key={f.label} class="primary small" title={f.title} onClick={() => store.applyFix(f)}>{f.label}</button>)}
            </div>
          )}
          {cs.report && <details><summary>Report</summary><pre class="report">{JSON.stringify(cs.report, null, 1)}</pre></details>}
        </div>
      )}
    </section>
  );
}
