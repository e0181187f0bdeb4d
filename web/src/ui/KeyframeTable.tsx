import { useEffect, useState } from "preact/hooks";
import type { FeasibilityMap } from "../analysis";
import { CANNED, clone, isMotion, parseLoc, poseAt, type Item, type Keyframe } from "../ride";
import type { FieldError } from "../schema";
import type { EditorStore } from "../store";
import { fmt, itemFromRow, POSE_COLS, rowFromItem, type Row } from "../table";
import { useEmitter } from "./hooks";

type Draft = { text: string; base: string };

/** The cell's text in the row (field and optional index) and a setter on a copy. */
function cellText(row: Row, field: string, sub: number | null): string {
  const r = row as unknown as Record<string, string | string[]>;
  const key = ({ omega_rad_s: "omega", phase_deg: "phase" } as Record<string, string>)[field] ?? field;
  const v = r[key];
  return Array.isArray(v) ? v[sub ?? 0] : (v as string);
}

function withCell(row: Row, field: string, sub: number | null, text: string): Row {
  const r = structuredClone(row) as unknown as Record<string, string | string[]>;
  const key = ({ omega_rad_s: "omega", phase_deg: "phase" } as Record<string, string>)[field] ?? field;
  if (Array.isArray(r[key])) (r[key] as string[])[sub ?? 0] = text;
  else r[key] = text;
  return r as unknown as Row;
}

const matches = (e: FieldError, field: string, sub: number | null) => {
  const l = parseLoc(e.loc);
  return l.field === field && (l.sub === null || l.sub === sub);
};

export function KeyframeTable({ store, feas, margin }: { store: EditorStore; feas: FeasibilityMap; margin: number }) {
  useEmitter(feas);
  const [drafts, setDrafts] = useState<Record<string, Draft>>({});
  const [localErr, setLocalErr] = useState<Record<string, FieldError>>({});
  const doc = store.doc;
  const items = doc.keyframes;
  const rig = doc.rig ?? "williams2007";
  useEffect(() => { if (items.length && !performance.getEntriesByName("vss:table").length) performance.mark("vss:table"); });

  const onCell = (i: number, field: string, sub: number | null, text: string) => {
    const key = `${i}:${field}:${sub ?? ""}`;
    const item = items[i];
    const row = withCell(rowFromItem(item), field, sub, text);
    const { item: next, errors } = itemFromRow(row, i, item);
    const mine = errors.find((e) => matches(e, field, sub));
    if (mine) {
      setDrafts((d) => ({ ...d, [key]: { text, base: cellText(rowFromItem(item), field, sub) } }));
      setLocalErr((l) => ({ ...l, [key]: mine }));
      return;
    }
    setLocalErr((l) => { const c = { ...l }; delete c[key]; return c; });
    setDrafts((d) => ({ ...d, [key]: { text, base: cellText(rowFromItem(next), field, sub) } }));
    store.edit((dd) => { dd.keyframes[i] = next; }, `cell:${key}`);
  };

  const endCell = (i: number, field: string, sub: number | null) => {
    const key = `${i}:${field}:${sub ?? ""}`;
    setDrafts((d) => { const c = { ...d }; delete c[key]; return c; });
    setLocalErr((l) => { const c = { ...l }; delete c[key]; return c; });
    store.history.seal();
  };

  const numCell = (i: number, row: Row, field: string, sub: number | null, errs: FieldError[], placeholder = "", title = "") => {
    const key = `${i}:${field}:${sub ?? ""}`;
    const docText = cellText(row, field, sub);
    const d = drafts[key];
    const text = d && d.base === docText ? d.text : docText;
    const bad = errs.some((e) => matches(e, field, sub)) || !!localErr[key];
    const loc = `keyframes[${i}].${field}${sub === null ? "" : `[${sub}]`}`;
    return (
      <td>
        <input type="text" inputMode="decimal" aria-label={loc} data-loc={loc} value={text} placeholder={placeholder} title={title || loc}
               class={bad ? "invalid" : ""} onInput={(e) => onCell(i, field, sub, (e.target as HTMLInputElement).value)}
               onBlur={() => endCell(i, field, sub)} onFocus={() => store.select(i)} />
      </td>
    );
  };

  const insertAfter = (i: number | null, item?: Item) => {
    store.edit((d) => {
      const at = i === null ? d.keyframes.length - 1 : i;
      const base = poseAt(d.keyframes, at);
      const kf: Item = item ? clone(item) : { pose: [base[0] + 0.1, base[1], base[2], base[3], base[4], base[5]].map((v) => Math.round(v * 1e4) / 1e4) };
      d.keyframes.splice(at + 1, 0, kf);
    });
    store.select(i === null ? store.doc.keyframes.length - 1 : i + 1);
  };
  const move = (i: number, by: number) => {
    const j = i + by;
    if (j < 0 || j >= items.length) return;
    store.edit((d) => { const [x] = d.keyframes.splice(i, 1); d.keyframes.splice(j, 0, x); });
    store.select(j);
  };
  const remove = (i: number) => {
    if (items.length <= 1) return;
    store.edit((d) => { d.keyframes.splice(i, 1); });
    store.select(Math.min(i, store.doc.keyframes.length - 1));
  };

  const sel = store.selected;
  const rows: preact.JSX.Element[] = [];
  items.forEach((item, i) => {
    const row = rowFromItem(item);
    const errs = store.errorsAt(i);
    const mine = Object.entries(localErr).filter(([k]) => k.startsWith(`${i}:`)).map(([, e]) => e);
    const allErrs = [...mine, ...errs];
    const cls = `${sel === i ? "sel" : ""}`;
    const actions = (
      <td class="row" style={{ flexWrap: "nowrap", gap: "2px" }}>
        <button class="small" title="Move up (Alt+↑)" aria-label={`move keyframe ${i} up`} onClick={(e) => { e.stopPropagation(); move(i, -1); }} disabled={i === 0}>↑</button>
        <button class="small" title="Move down (Alt+↓)" aria-label={`move keyframe ${i} down`} onClick={(e) => { e.stopPropagation(); move(i, 1); }} disabled={i === items.length - 1}>↓</button>
        <button class="small" title="Duplicate below" aria-label={`duplicate keyframe ${i}`} onClick={(e) => { e.stopPropagation(); insertAfter(i, item); }}>+</button>
        <button class="small danger" title="Delete (Del)" aria-label={`delete keyframe ${i}`} onClick={(e) => { e.stopPropagation(); remove(i); }} disabled={items.length <= 1}>×</button>
      </td>
    );
    if (row.kind === "samples") {
      rows.push(
        <tr key={`s${i}`} class={cls} data-index={i} onClick={() => store.select(i)}>
          <td class="idx" title="sampled motion: pose offsets from where it starts (e.g. a motion cue); edit it in the source view or cue it again"><span class="kind">SAMPLES</span> {i}</td>
          <td colSpan={8} class="muted" style={{ textAlign: "left" }}>{row.count} poses at {row.rate} Hz: {row.duration} s{row.label ? ` · ${row.label}` : ""}</td>
          <td colSpan={2} class="muted" style={{ fontSize: "11px" }}>authored</td>
          {actions}
        </tr>,
      );
    } else if (isMotion(item)) {
      const r = row as Extract<Row, { kind: "motion" }>;
      rows.push(
        <tr key={`m${i}`} class={`${cls} sub`} data-index={i} onClick={() => store.select(i)}>
          <td class="idx" title="canned motion: sines about the pose where it starts"><span class="kind">SINE</span> {i}</td>
          {POSE_COLS.map((c, k) => numCell(i, r, "amplitude", k, allErrs, "0", `amplitude ${c} (${k < 3 ? "m" : "deg"})`))}
          {numCell(i, r, "duration", null, allErrs, "s", "duration [s]")}
          {numCell(i, r, "ramp", null, allErrs, "1", "fade-in and fade-out [s]")}
          <td colSpan={2} class="muted" style={{ fontSize: "11px" }}>amp · dur · ramp</td>
          {actions}
        </tr>,
        <tr key={`mw${i}`} class={`${cls} sub`} data-index={i} onClick={() => store.select(i)}>
          <td class="idx muted">ω</td>
          {POSE_COLS.map((c, k) => numCell(i, r, "omega_rad_s", k, allErrs, "0", `angular frequency ${c} [rad/s]`))}
          <td colSpan={5} class="muted" style={{ fontSize: "11px", textAlign: "left" }}>rad/s</td>
        </tr>,
        <tr key={`mp${i}`} class={cls} data-index={i} onClick={() => store.select(i)}>
          <td class="idx muted">φ</td>
          {POSE_COLS.map((c, k) => numCell(i, r, "phase_deg", k, allErrs, "0", `phase ${c} [deg]`))}
          <td colSpan={5} class="muted" style={{ fontSize: "11px", textAlign: "left" }}>deg</td>
        </tr>,
      );
    } else {
      const r = row as Extract<Row, { kind: "pose" }>;
      const f = feas.get(rig, (item as Keyframe).pose, margin);
      const dot = f === "pending" || !f ? "dot" : f.feasible ? "dot ok" : "dot bad";
      const dotTitle = f === "pending" || !f ? "checking the static tension margin…" : f.feasible ? `statically feasible: margin ${f.margin.toFixed(0)} N` : `outside the feasible workspace: margin ${Number.isFinite(f.margin) ? f.margin.toFixed(0) : "?"} N (needs ${margin} N)`;
      rows.push(
        <tr key={`k${i}`} class={cls} data-index={i} onClick={() => store.select(i)}>
          <td class="idx"><span class={dot} title={dotTitle} data-feasible={f === "pending" || !f ? "" : String(f.feasible)} /> {i}</td>
          {POSE_COLS.map((c, k) => numCell(i, r, "pose", k, allErrs, "", `${c} [${k < 3 ? "m" : "deg"}]`))}
          {numCell(i, r, "t", null, allErrs, "—", "absolute ride time wanted here [s] (empty: planned)")}
          {numCell(i, r, "hold", null, allErrs, "0", "seconds at rest here")}
          <td><input type="checkbox" aria-label={`keyframes[${i}].stop`} checked={r.stop} title="come to rest here"
                     onChange={(e) => store.edit((d) => { const k = d.keyframes[i] as Keyframe; if ((e.target as HTMLInputElement).checked) k.stop = true; else delete k.stop; })} /></td>
          <td>
            <select aria-label={`keyframes[${i}].interpolation`} value={r.interpolation} class={allErrs.some((e) => matches(e, "interpolation", null)) ? "invalid" : ""}
                    onChange={(e) => store.edit((d) => { const k = d.keyframes[i] as Keyframe; const v = (e.target as HTMLSelectElement).value; if (v === "ptp") k.interpolation = "ptp"; else delete k.interpolation; })}>
              <option value="spline">spline</option>
              <option value="ptp">ptp</option>
            </select>
          </td>
          {actions}
        </tr>,
      );
    }
    for (const e of allErrs) {
      rows.push(<tr key={`e${i}:${e.loc}:${e.msg}`} class="err-line" data-error-index={i}><td colSpan={13} role="alert">{e.loc}: {e.msg}</td></tr>);
    }
  });

  return (
    <div class="col" style={{ display: "flex", flexDirection: "column", minHeight: 0, flex: 1 }}>
      <div class="row" style={{ marginBottom: "6px" }}>
        <button class="small" onClick={() => insertAfter(sel)} title="New keyframe after the selected one (N)">+ Keyframe</button>
        <select class="small" aria-label="Insert a canned motion" value="" onChange={(e) => {
          const m = CANNED.find((c) => c.name === (e.target as HTMLSelectElement).value);
          if (m) insertAfter(sel, m.motion);
        }}>
          <option value="">+ Canned motion…</option>
          {CANNED.map((c) => <option key={c.name} value={c.name}>{c.name}</option>)}
        </select>
        <span class="spacer" />
        <span class="muted">{items.length} item{items.length === 1 ? "" : "s"} · pose x y z [m], α β γ [deg] (Z-Y-X)</span>
      </div>
      <div class="scroll">
        <table class="kf" aria-label="Keyframes">
          <thead>
            <tr>
              <th>#</th>{POSE_COLS.map((c, k) => <th key={c}>{c} {k < 3 ? "m" : "°"}</th>)}
              <th>t s</th><th>hold s</th><th>stop</th><th>interp.</th><th />
            </tr>
          </thead>
          <tbody>{rows}</tbody>
        </table>
      </div>
    </div>
  );
}

export { fmt };
