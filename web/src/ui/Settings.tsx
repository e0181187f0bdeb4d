import type { RigSummary } from "../api";
import type { EditorStore } from "../store";

/** Ride-level fields: name, description, rig, output rate, transitions, planning options. */
export function Settings({ store, rigs }: { store: EditorStore; rigs: RigSummary[] }) {
  const d = store.doc;
  const planning = (d.planning ?? {}) as Record<string, unknown>;
  const errs = store.clientErrors.concat(store.serverErrors);
  const bad = (loc: string) => errs.some((e) => e.loc === loc || e.loc.startsWith(loc + "."));
  const num = (v: string) => (v.trim() === "" ? undefined : Number(v));
  const setPlanning = (k: string, v: unknown) => store.edit((x) => {
    const p = { ...(x.planning ?? {}) } as Record<string, unknown>;
    if (v === undefined || v === "" || Number.isNaN(v)) delete p[k]; else p[k] = v;
    x.planning = p;
    if (!Object.keys(p).length) delete x.planning;
  }, `planning:${k}`);
  return (
    <div class="settings scroll">
      <label>Name<input type="text" aria-label="name" class={bad("name") ? "invalid" : ""} value={d.name} onInput={(e) => store.edit((x) => { x.name = (e.target as HTMLInputElement).value; }, "name")} /></label>
      <label>Description<input type="text" aria-label="description" value={d.description ?? ""} onInput={(e) => store.edit((x) => { const v = (e.target as HTMLInputElement).value; if (v) x.description = v; else delete x.description; }, "description")} /></label>
      <label>Rig
        <select aria-label="rig" value={d.rig ?? "williams2007"} onChange={(e) => store.edit((x) => { x.rig = (e.target as HTMLSelectElement).value; })}>
          {rigs.map((r) => <option key={r.id} value={r.builtin ? r.name : r.id}>{r.name}{r.builtin ? " (built-in)" : ""}</option>)}
          {!rigs.some((r) => r.name === d.rig || r.id === d.rig) && <option value={d.rig}>{d.rig}</option>}
        </select>
      </label>
      <label>Output rate [Hz]<input type="text" aria-label="output_rate_hz" class={bad("output_rate_hz") ? "invalid" : ""} value={String(d.output_rate_hz ?? 1000)}
        onInput={(e) => { const v = num((e.target as HTMLInputElement).value); if (v !== undefined && Number.isFinite(v)) store.edit((x) => { x.output_rate_hz = v; }, "rate"); }} /></label>
      <label>From home<input type="checkbox" aria-label="transitions.from_home" checked={!!d.transitions?.from_home} onChange={(e) => store.edit((x) => { x.transitions = { ...(x.transitions ?? {}), from_home: (e.target as HTMLInputElement).checked }; })} /></label>
      <label>To home<input type="checkbox" aria-label="transitions.to_home" checked={!!d.transitions?.to_home} onChange={(e) => store.edit((x) => { x.transitions = { ...(x.transitions ?? {}), to_home: (e.target as HTMLInputElement).checked }; })} /></label>
      <h3 style={{ marginTop: "12px" }}>Planning</h3>
      <label>Tension margin [N]<input type="text" aria-label="planning.tension_margin_N" class={bad("planning.tension_margin_N") ? "invalid" : ""} placeholder="5" value={planning.tension_margin_N === undefined ? "" : String(planning.tension_margin_N)} onInput={(e) => setPlanning("tension_margin_N", num((e.target as HTMLInputElement).value))} /></label>
      <label>Limit fraction<input type="text" aria-label="planning.limit_fraction" class={bad("planning.limit_fraction") ? "invalid" : ""} placeholder="0.99" value={planning.limit_fraction === undefined ? "" : String(planning.limit_fraction)} onInput={(e) => setPlanning("limit_fraction", num((e.target as HTMLInputElement).value))} /></label>
      <label>Jerk fraction<input type="text" aria-label="planning.jerk_fraction" class={bad("planning.jerk_fraction") ? "invalid" : ""} placeholder="0.97" value={planning.jerk_fraction === undefined ? "" : String(planning.jerk_fraction)} onInput={(e) => setPlanning("jerk_fraction", num((e.target as HTMLInputElement).value))} /></label>
      <label>Stretch infeasible<input type="checkbox" aria-label="planning.stretch_infeasible" checked={!!planning.stretch_infeasible} onChange={(e) => setPlanning("stretch_infeasible", (e.target as HTMLInputElement).checked || undefined)} /></label>
      {errs.filter((e) => !e.loc.startsWith("keyframes")).map((e) => <div class="bad" key={e.loc + e.msg} role="alert">{e.loc}: {e.msg}</div>)}
      <p class="muted">Limits and safety overrides: edit them in the Source tab (same keys as the rig file; a ride may only tighten safety).</p>
    </div>
  );
}
