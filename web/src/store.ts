// The editor's state: the ride being edited (compact form), its server identity (id, ETag,
// revision), undo history, selection, errors from the schema and from the service, drafts,
// the compile job and the loaded track. Views subscribe; every edit goes through `edit`.

import { Api, ApiError, type Job } from "./api";
import { RigModel, type RigDoc } from "./geometry";
import { History } from "./history";
import type { DecodedTrack } from "./mcap";
import { canonical, clone, compact, fixesFor, isMotion, parseLoc, shapeError, stripIdentity, type Fix, type InfeasibleReport, type RideDoc, type SegmentReport } from "./ride";
import { Validator, type FieldError } from "./schema";
import type { WorkerReply } from "./trackTypes";

export type Listener = () => void;

export class Emitter {
  private ls = new Set<Listener>();
  version = 0;
  subscribe(l: Listener): () => void { this.ls.add(l); return () => this.ls.delete(l); }
  emit(): void { this.version++; for (const l of [...this.ls]) l(); }
}

export interface Draft { doc: RideDoc; baseRevision: number; savedAt: number }

export const drafts = {
  key: (id: string) => `vss.draft.${id}`,
  get(id: string): Draft | null {
    try { const s = localStorage.getItem(this.key(id)); return s ? (JSON.parse(s) as Draft) : null; } catch { return null; }
  },
  put(id: string, d: Draft) { try { localStorage.setItem(this.key(id), JSON.stringify(d)); } catch { /* storage full or off */ } },
  drop(id: string) { try { localStorage.removeItem(this.key(id)); } catch { /* ignore */ } },
};

export interface CompileState {
  phase: "idle" | "saving" | "queued" | "running" | "verified" | "failed" | "cancelled" | "error";
  job: Job | null;
  progress: number;
  stage: string;
  message: string;
  report: InfeasibleReport | null; // the infeasibility report of a failed job
  fixes: Fix[];
  summary: Record<string, unknown> | null; // the job report of a verified track
  doc: RideDoc | null; // the document that was compiled
  startedAt: number;
  verifiedAt?: number; // performance.now() when the job was seen to succeed
}

export interface LoadedTrack {
  track: DecodedTrack;
  riderG: Float32Array[];
  msdvT: Float64Array;
  msdv: Float32Array[];
  sha256: string;
  etag: string;
  url: string; // object URL of the MCAP for the download link
  reportUrl: string;
  fileName: string;
  bytes: number;
  rig: RigModel;
  limits: Record<string, number | null>;
  jobId: string;
  revision: number | null;
  timings: { download_ms: number; decode_ms: number; total_ms: number; ready_ms: number };
}

export interface Conflict { message: string; currentRevision: number | null }

const IDLE: CompileState = { phase: "idle", job: null, progress: 0, stage: "", message: "", report: null, fixes: [], summary: null, doc: null, startedAt: 0 };

export class EditorStore extends Emitter {
  doc: RideDoc;
  saved: RideDoc;
  etag = "";
  revision = 0;
  history = new History<RideDoc>();
  selected: number | null = null;
  serverErrors: FieldError[] = [];
  banner: { kind: "error" | "info"; text: string } | null = null;
  conflict: Conflict | null = null;
  draft: Draft | null = null; // a stored draft offered for restore
  saving = false;
  compileState: CompileState = { ...IDLE };
  track: LoadedTrack | null = null;
  trackLoading: { stage: string; fraction: number } | null = null;
  /** Compile progress and track-loading progress (the compile panel listens; the editor does not). */
  readonly progress = new Emitter();
  rig: RigModel | null = null;
  rigError = "";
  private validator: Validator | null = null;
  schema: Record<string, unknown> | null = null;
  private draftTimer: ReturnType<typeof setTimeout> | null = null;
  private worker: Worker | null = null;
  private workerBusy = false; // a track is loading in `worker`
  trackWorkerStarts = 0; // track workers started (one serves every load that finds it idle)
  private abort: AbortController | null = null;
  private clientErrorsCache: { v: number; errs: FieldError[] } = { v: -1, errs: [] };

  loaded = false;

  constructor(readonly api: Api, readonly id: string) {
    super();
    this.doc = { name: "", keyframes: [] };
    this.saved = this.doc;
  }

  /** Load the ride, the ride schema (validation, defaults) and the rig; offer a stored draft. */
  async load(): Promise<void> {
    const [r, schema] = await Promise.all([this.api.getRide(this.id), this.api.cachedSchema("ride")]);
    this.schema = schema;
    this.validator = schema ? new Validator(schema) : null;
    this.adopt(r.data, r.etag ?? "");
    if (this.selected === null && this.doc.keyframes.length) this.selected = 0; // the 3-D view shows the first pose at once
    this.loaded = true;
    performance.mark("vss:ride-loaded");
    const d = drafts.get(this.id);
    this.draft = d && canonical(d.doc) !== canonical(this.saved) ? d : null;
    this.emit();
    await Promise.all([this.loadRig(), this.loadLastTrack()]);
  }

  private adopt(data: Record<string, unknown>, etag: string) {
    this.etag = etag;
    this.revision = Number(data.revision ?? 0);
    this.saved = compact(stripIdentity(data), this.schema ?? undefined);
    this.doc = clone(this.saved);
    this.conflict = null;
  }

  async loadRig(): Promise<void> {
    const ref = this.doc.rig ?? "williams2007";
    if (this.rig && (this.rig.doc.name === ref || this.rig.doc.id === ref)) return;
    try {
      let r;
      try {
        r = await this.api.getRig(ref);
      } catch (e) {
        if (!(e instanceof ApiError) || e.status !== 404) throw e;
        const list = (await this.api.listRigs()).data;
        const hit = list.find((x) => x.name === ref || x.id === ref);
        if (!hit) throw e;
        r = await this.api.getRig(hit.id);
      }
      this.rig = new RigModel(r.data as unknown as RigDoc);
      this.rigError = "";
    } catch (e) {
      this.rigError = `rig ${ref}: ${(e as Error).message}`;
    }
    this.emit();
  }

  /** A verified track of the current revision from an earlier session (not compiled again). */
  private async loadLastTrack(): Promise<void> {
    try {
      const jobs = (await this.api.jobs(`ride_id=${encodeURIComponent(this.id)}&kind=compile&limit=500`)).data;
      const hit = [...jobs].reverse().find((j) => j.state === "succeeded" && j.revision === this.revision && j.track_url);
      if (hit && !this.track && this.compileState.phase === "idle") {
        this.compileState = { ...IDLE, phase: "verified", job: hit, progress: 1, stage: "done", summary: hit.report, doc: clone(this.saved), startedAt: performance.now() };
        this.emit();
        this.loadTrack(hit);
      }
    } catch {
      /* optional */
    }
  }

  get dirty(): boolean { return canonical(this.doc) !== canonical(this.saved); }

  /** Schema errors of the current document (cached per version). */
  get clientErrors(): FieldError[] {
    if (this.clientErrorsCache.v !== this.version) {
      this.clientErrorsCache = { v: this.version, errs: this.validator ? this.validator.validate(this.doc) : [] };
    }
    return this.clientErrorsCache.errs;
  }

  /** Errors of one keyframe (schema, service, compile), for its row. */
  errorsAt(index: number): FieldError[] {
    const all = [...this.clientErrors, ...this.serverErrors];
    return all.filter((e) => parseLoc(e.loc).index === index);
  }

  /** Apply an edit to a copy of the document; `key` coalesces one gesture into one undo step. */
  edit(fn: (d: RideDoc) => RideDoc | void, key: string | null = null): void {
    const before = this.doc;
    const copy = clone(before);
    const next = fn(copy) ?? copy;
    if (canonical(next) === canonical(before)) return;
    this.history.push(before, key);
    this.doc = next;
    this.afterEdit(before);
  }

  replaceDoc(next: RideDoc, key: string | null = null): void {
    this.edit(() => clone(next), key);
  }

  private afterEdit(before?: RideDoc) {
    // the service's errors stay on the rows they name until those rows change
    const b = before?.keyframes, a = this.doc.keyframes;
    this.serverErrors = !b || b.length !== a.length ? [] : this.serverErrors.filter((e) => {
      const i = parseLoc(e.loc).index;
      return i !== null && canonical(b[i]) === canonical(a[i]);
    });
    if (this.selected !== null && this.selected >= this.doc.keyframes.length) this.selected = this.doc.keyframes.length ? this.doc.keyframes.length - 1 : null;
    this.scheduleDraft();
    if ((this.doc.rig ?? "williams2007") !== (this.rig?.doc.name ?? "")) void this.loadRig();
    this.emit();
  }

  undo(): void {
    const prev = this.history.undo(this.doc);
    if (prev) { const b = this.doc; this.doc = prev; this.afterEdit(b); }
  }

  redo(): void {
    const next = this.history.redo(this.doc);
    if (next) { const b = this.doc; this.doc = next; this.afterEdit(b); }
  }

  select(i: number | null): void {
    if (i !== null && (i < 0 || i >= this.doc.keyframes.length)) return;
    if (this.selected === i) return;
    this.selected = i;
    this.history.seal();
    this.emit();
  }

  private scheduleDraft() {
    if (this.draftTimer) clearTimeout(this.draftTimer);
    this.draftTimer = setTimeout(() => {
      if (this.dirty) drafts.put(this.id, { doc: this.doc, baseRevision: this.revision, savedAt: Date.now() });
      else drafts.drop(this.id);
    }, 300);
  }

  restoreDraft(): void {
    if (!this.draft) return;
    const d = this.draft;
    this.draft = null;
    if (shapeError(d.doc)) { drafts.drop(this.id); this.emit(); return; }
    this.replaceDoc(d.doc);
  }

  discardDraft(): void {
    drafts.drop(this.id);
    this.draft = null;
    this.emit();
  }

  /** PUT the document with If-Match; a 412 becomes a conflict the editor offers to reload. */
  async save(): Promise<boolean> {
    if (this.saving) return false;
    const errs = this.clientErrors;
    if (errs.length) {
      this.banner = { kind: "error", text: `Fix ${errs.length} error${errs.length > 1 ? "s" : ""} before saving: ${errs[0].loc}: ${errs[0].msg}` };
      this.emit();
      return false;
    }
    if (!this.dirty) return true;
    this.saving = true;
    this.banner = null;
    this.emit();
    try {
      const r = await this.api.updateRide(this.id, this.doc, this.etag);
      const sent = this.doc;
      this.etag = r.etag ?? this.etag;
      this.revision = Number(r.data.revision ?? this.revision + 1);
      this.saved = compact(stripIdentity(r.data), this.schema ?? undefined);
      if (canonical(sent) === canonical(this.doc)) this.doc = clone(this.saved);
      this.serverErrors = [];
      this.conflict = null;
      drafts.drop(this.id);
      this.draft = null;
      return true;
    } catch (e) {
      this.handleError(e, "Save failed");
      return false;
    } finally {
      this.saving = false;
      this.emit();
    }
  }

  handleError(e: unknown, what: string): void {
    if (e instanceof ApiError) {
      if (e.status === 412 || e.status === 428) {
        const cur = e.problem.current_revision;
        this.conflict = {
          message: e.status === 412
            ? `This ride was changed elsewhere${typeof cur === "number" ? ` (now at revision ${cur}; you edited revision ${this.revision})` : ""}. ${e.detail}`
            : `${e.title}: ${e.detail}`,
          currentRevision: typeof cur === "number" ? cur : null,
        };
      } else {
        this.serverErrors = e.errors;
        this.banner = { kind: "error", text: `${what}: ${e.detail}` };
        const first = e.errors.map((x) => parseLoc(x.loc).index).find((i) => i !== null);
        if (first !== undefined && first !== null) this.selected = first;
      }
    } else {
      this.banner = { kind: "error", text: `${what}: ${(e as Error).message}` };
    }
  }

  /** Drop local edits and load the service's current revision. */
  async reload(): Promise<void> {
    const r = await this.api.getRide(this.id);
    this.adopt(r.data, r.etag ?? "");
    this.history.clear();
    drafts.drop(this.id);
    this.draft = null;
    this.serverErrors = [];
    this.banner = { kind: "info", text: `Reloaded revision ${this.revision}.` };
    this.emit();
  }

  // ------------------------------------------------------------------ compile

  async compile(): Promise<void> {
    if (["saving", "queued", "running"].includes(this.compileState.phase)) return;
    this.abort?.abort();
    const abort = (this.abort = new AbortController());
    this.compileState = { ...IDLE, phase: "saving", stage: "saving", startedAt: performance.now() };
    this.emit();
    if (!this.worker) this.trackWorker(); // started now, it is ready (zstd, readers) when the track is
    if (this.dirty || this.clientErrors.length) {
      const ok = await this.save();
      if (!ok) { this.compileState = { ...IDLE, phase: "error", message: this.banner?.text ?? this.conflict?.message ?? "save failed" }; this.emit(); return; }
    }
    const doc = clone(this.saved);
    try {
      const r = await this.api.compile(this.id);
      const job0 = r.data;
      this.compileState = { ...this.compileState, phase: "queued", job: job0, stage: job0.stage, progress: job0.progress, doc };
      this.emit();
      const job = await this.api.waitJob(job0.id, (j) => {
        const cs = this.compileState;
        const phase = j.state === "running" ? "running" : cs.phase;
        if (phase === cs.phase && j.progress === cs.progress && j.stage === cs.stage) return;
        this.compileState = { ...cs, job: j, phase, progress: j.progress, stage: j.stage };
        // progress re-renders the compile panel only; a new phase the whole editor
        if (phase !== cs.phase) this.emit(); else this.progress.emit();
      }, abort.signal);
      if (job.state === "succeeded") {
        this.compileState = { ...this.compileState, phase: "verified", job, progress: 1, stage: "done", summary: job.report, verifiedAt: performance.now() };
        this.serverErrors = [];
        this.emit();
        this.loadTrack(job);
      } else if (job.state === "failed") {
        const err = job.error ?? {};
        const report = (err.report ?? null) as InfeasibleReport | null;
        const errors = Array.isArray(err.errors) ? err.errors : [];
        const locErrors: FieldError[] = [...errors];
        if (report && typeof report.keyframe === "number") {
          const field = /wrench-feasible|tension margin/.test(String(report.kind ?? report.constraint ?? "")) ? "pose" : timingField(doc, report.keyframe);
          locErrors.push({ loc: `keyframes[${report.keyframe}]${field ? "." + field : ""}`, msg: err.message ?? "infeasible" });
        }
        this.serverErrors = locErrors;
        const at = locErrors.map((x) => parseLoc(x.loc).index).find((i) => i !== null);
        if (at !== undefined && at !== null) this.selected = at;
        this.compileState = { ...this.compileState, phase: "failed", job, message: err.message ?? "the compile failed", report, fixes: fixesFor(this.doc, report) };
        this.emit();
      } else {
        this.compileState = { ...this.compileState, phase: "cancelled", job, message: "cancelled" };
        this.emit();
      }
    } catch (e) {
      if ((e as Error).name === "AbortError") return;
      this.handleError(e, "Compile failed");
      this.compileState = { ...this.compileState, phase: "error", message: e instanceof ApiError ? `${e.title}: ${e.detail}` : (e as Error).message };
      this.emit();
    }
  }

  async cancelCompile(): Promise<void> {
    const j = this.compileState.job;
    if (!j) return;
    try { await this.api.cancelJob(j.id); } catch { /* already final */ }
  }

  applyFix(fix: Fix): void {
    this.replaceDoc(fix.apply(this.doc));
    this.compileState = { ...this.compileState, fixes: [] };
    this.banner = { kind: "info", text: `Applied: ${fix.title}. Compile again to check.` };
    this.emit();
  }

  // ------------------------------------------------------------------ track

  /** The idle track worker, else a new one (a worker still loading a track is stopped: its
   *  track is not wanted any more). A worker serves load after load: its start, its zstd and
   *  its readers' imports are paid once, while the first compile runs. */
  private trackWorker(): Worker {
    if (this.worker && !this.workerBusy) return this.worker;
    this.worker?.terminate();
    this.workerBusy = false;
    this.trackWorkerStarts += 1;
    const w = (this.worker = new Worker(new URL("./trackWorker.ts", import.meta.url), { type: "module" }));
    // from its start (a worker started ahead may fail before any load: the next load starts another)
    w.onerror = (e) => {
      if (this.worker !== w) return;
      w.terminate();
      this.worker = null;
      const loading = this.workerBusy;
      this.workerBusy = false;
      if (!loading) return;
      this.trackLoading = null;
      this.banner = { kind: "error", text: `Track worker: ${e.message}` };
      this.emit();
    };
    return w;
  }

  loadTrack(job: Job): void {
    if (!job.track_url) return;
    const w = this.trackWorker();
    this.workerBusy = true;
    const t0 = performance.now();
    this.trackLoading = { stage: "download", fraction: 0 };
    this.emit();
    w.onmessage = (ev: MessageEvent<WorkerReply>) => {
      if (this.worker !== w) return;
      const m = ev.data;
      if (m.type === "progress") { this.trackLoading = { stage: m.stage, fraction: m.fraction }; this.progress.emit(); return; }
      this.workerBusy = false;
      this.trackLoading = null;
      if (m.type === "error") { this.banner = { kind: "error", text: `Track: ${m.message}` }; this.emit(); return; }
      if (this.track) { URL.revokeObjectURL(this.track.url); URL.revokeObjectURL(this.track.reportUrl); }
      const rigDoc = JSON.parse(m.track.meta.rig ?? "{}") as RigDoc;
      const name = `${(job.report as { ride?: string } | null)?.ride ?? this.doc.name ?? "track"}-r${job.revision ?? ""}`;
      const reportText = m.track.attachments["verification.json"] ?? JSON.stringify(job.report ?? {}, null, 1);
      this.track = {
        track: m.track, riderG: m.riderG, msdvT: m.msdvT, msdv: m.msdv, sha256: m.sha256, etag: m.etag,
        url: URL.createObjectURL(m.blob), reportUrl: URL.createObjectURL(new Blob([reportText], { type: "application/json" })),
        fileName: name.replace(/[^\w.-]+/g, "_"), bytes: m.bytes, rig: new RigModel(rigDoc),
        limits: JSON.parse(m.track.meta.limits ?? "{}"), jobId: job.id, revision: job.revision,
        timings: { ...m.timings, ready_ms: performance.now() - t0 },
      };
      this.emit();
    };
    w.postMessage({ url: job.track_url, key: this.api.key });
  }

  /** The job's per-segment summary when the track matches the document being edited. */
  get plannedSegments(): SegmentReport[] | null {
    const cs = this.compileState;
    if (cs.phase !== "verified" || !cs.summary || !cs.doc) return null;
    if (canonical(cs.doc.keyframes) !== canonical(this.doc.keyframes) || canonical(cs.doc.transitions ?? {}) !== canonical(this.doc.transitions ?? {})) return null;
    return (cs.summary.segments as SegmentReport[]) ?? null;
  }

  dispose(): void {
    this.abort?.abort();
    this.worker?.terminate();
    if (this.track) { URL.revokeObjectURL(this.track.url); URL.revokeObjectURL(this.track.reportUrl); }
  }
}

/** The field a timing failure at keyframe k belongs to: its `t`, or its duration for a motion. */
function timingField(doc: RideDoc, k: number): string {
  const it = doc.keyframes[k];
  if (!it) return "";
  if (isMotion(it)) return "duration";
  return it.t !== undefined && it.t !== null ? "t" : "";
}

// ------------------------------------------------------------------ playback clock

export class Playback extends Emitter {
  time = 0;
  duration = 0;
  playing = false;
  speed = 1;
  private raf = 0;
  private last = 0;
  private tickers = new Set<(t: number) => void>();
  frames = 0; // frames drawn while playing (for the benchmark)

  onTick(f: (t: number) => void): () => void { this.tickers.add(f); return () => this.tickers.delete(f); }

  lastFrameMs = 0; // interval between the last two frames while playing

  private tick = (now: number) => {
    this.lastFrameMs = now - this.last;
    const dt = Math.min(0.1, (now - this.last) / 1000);
    this.last = now;
    let t = this.time + dt * this.speed;
    if (t >= this.duration) { t = this.duration; this.playing = false; }
    this.time = t;
    this.frames++;
    for (const f of this.tickers) f(t);
    if (this.playing) this.raf = requestAnimationFrame(this.tick);
    else this.emit();
  };

  play(): void {
    if (this.playing || this.duration <= 0) return;
    if (this.time >= this.duration - 1e-9) this.time = 0;
    this.playing = true;
    this.last = performance.now();
    this.lastFrameMs = 0;
    this.raf = requestAnimationFrame(this.tick);
    this.emit();
  }

  pause(): void {
    if (!this.playing) return;
    this.playing = false;
    cancelAnimationFrame(this.raf);
    this.emit();
  }

  toggle(): void { if (this.playing) this.pause(); else this.play(); }

  /** Move the playhead: the tickers draw it (no re-render of the views: scrubbing is 60 Hz). */
  seek(t: number): void {
    this.time = Math.max(0, Math.min(this.duration, t));
    for (const f of this.tickers) f(this.time);
  }

  setDuration(d: number): void {
    this.duration = d;
    if (this.time > d) this.time = d;
    this.emit();
  }
}
