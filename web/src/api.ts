// The service's HTTP API, same origin (`vss serve` serves this app at / and the API at /v1).
// Defensive by design: every PUT/DELETE of a ride carries If-Match; 503 and 429 are retried
// after Retry-After (bounded); every error becomes an ApiError carrying the RFC 9457 problem
// (title, detail, errors [{loc, msg}], report) for the view that shows it where it belongs.

export interface Problem {
  type?: string;
  title?: string;
  status?: number;
  detail?: string;
  instance?: string;
  errors?: { loc: string; msg: string }[];
  report?: Record<string, unknown>;
  [k: string]: unknown;
}

export class ApiError extends Error {
  constructor(
    readonly status: number,
    readonly title: string,
    readonly detail: string,
    readonly problem: Problem = {},
  ) {
    super(detail || title || `HTTP ${status}`);
  }
  get errors(): { loc: string; msg: string }[] { return Array.isArray(this.problem.errors) ? this.problem.errors : []; }
  get report(): Record<string, unknown> | undefined { return this.problem.report; }
  get isConflict(): boolean { return this.status === 412 || this.status === 409; }

  static async from(res: Response): Promise<ApiError> {
    let p: Problem = {};
    const ct = res.headers.get("content-type") ?? "";
    try {
      if (ct.includes("json")) p = await res.json();
      else {
        const text = await res.text();
        p = { detail: text.slice(0, 500) };
      }
    } catch {
      /* empty body */
    }
    const title = typeof p.title === "string" ? p.title : defaultTitle(res.status);
    let detail = typeof p.detail === "string" ? p.detail : "";
    if (!detail && res.status === 428) detail = "the service requires If-Match on this request";
    return new ApiError(res.status, title, detail || title, p);
  }
}

function defaultTitle(status: number): string {
  return ({ 401: "Unauthorized", 403: "Forbidden", 404: "Not found", 409: "Conflict", 412: "Precondition failed", 413: "Request body too large",
    422: "Invalid request", 428: "If-Match required", 429: "Too many requests", 500: "Server error", 503: "Service unavailable" } as Record<number, string>)[status] ?? `HTTP ${status}`;
}

export interface Reply<T> { data: T; etag: string | null; location: string | null; status: number; headers: Headers }

export interface RequestOptions {
  body?: unknown;
  ifMatch?: string | null;
  signal?: AbortSignal;
  retries?: number;
}

const sleep = (ms: number, signal?: AbortSignal) => new Promise<void>((resolve, reject) => {
  const t = setTimeout(resolve, ms);
  signal?.addEventListener("abort", () => { clearTimeout(t); reject(new DOMException("aborted", "AbortError")); }, { once: true });
});

/** Retry-After in seconds (delta-seconds or an HTTP date), or null. */
export function retryAfterSeconds(h: string | null, now = Date.now()): number | null {
  if (!h) return null;
  const s = Number(h.trim());
  if (Number.isFinite(s)) return Math.max(0, s);
  const d = Date.parse(h);
  return Number.isFinite(d) ? Math.max(0, (d - now) / 1000) : null;
}

export interface RideSummary { id: string; name: string; revision: number; rig: string; updated: string; created: string; description?: string; keyframes: unknown[] }
export interface RigSummary { id: string; name: string; builtin: boolean; cables: number }
export interface Job {
  id: string; kind: "compile" | "workspace"; ride_id: string | null; revision: number | null; params: Record<string, unknown> | null;
  state: "queued" | "running" | "succeeded" | "failed" | "cancelled"; progress: number; stage: string; attempts: number;
  created: string; updated: string; reused_from: string | null; note: string | null;
  error: { error?: string; message?: string; report?: Record<string, unknown>; errors?: { loc: string; msg: string }[] } | null;
  report: Record<string, unknown> | null; track_url: string | null; track_sha256: string | null; track_bytes: number | null; plot_url: string | null;
}

export class Api {
  /** Called while waiting out a 503/429: seconds to wait, attempt number. */
  onBusy: ((seconds: number, attempt: number) => void) | null = null;

  constructor(readonly key: string, readonly base = "") {}

  headers(extra: Record<string, string> = {}): Record<string, string> {
    return { Authorization: `Bearer ${this.key}`, Accept: "application/json, application/problem+json", ...extra };
  }

  async request<T = unknown>(method: string, path: string, opts: RequestOptions = {}): Promise<Reply<T>> {
    const max = opts.retries ?? 4;
    for (let attempt = 0; ; attempt++) {
      const h = this.headers();
      if (opts.body !== undefined) h["Content-Type"] = "application/json";
      if (opts.ifMatch) h["If-Match"] = opts.ifMatch;
      let res: Response;
      try {
        res = await fetch(this.base + path, { method, headers: h, body: opts.body === undefined ? undefined : JSON.stringify(opts.body), signal: opts.signal, cache: "no-store" });
      } catch (e) {
        if ((e as Error).name === "AbortError") throw e;
        if (attempt < Math.min(max, 2)) { await sleep(500 * (attempt + 1), opts.signal); continue; }
        throw new ApiError(0, "Network error", `the service did not answer (${(e as Error).message})`);
      }
      if ((res.status === 503 || res.status === 429) && attempt < max) {
        const wait = Math.min(30, retryAfterSeconds(res.headers.get("Retry-After")) ?? 2 ** attempt);
        this.onBusy?.(wait, attempt + 1);
        await res.body?.cancel().catch(() => undefined);
        await sleep(wait * 1000, opts.signal);
        continue;
      }
      if (!res.ok) throw await ApiError.from(res);
      let data: unknown = null;
      if (res.status !== 204) {
        const ct = res.headers.get("content-type") ?? "";
        data = ct.includes("json") ? await res.json() : await res.text();
      }
      return { data: data as T, etag: res.headers.get("ETag"), location: res.headers.get("Location"), status: res.status, headers: res.headers };
    }
  }

  get<T>(path: string, opts?: RequestOptions) { return this.request<T>("GET", path, opts); }
  post<T>(path: string, body?: unknown, opts?: RequestOptions) { return this.request<T>("POST", path, { ...opts, body }); }

  // rides ------------------------------------------------------------------
  async listRides(): Promise<RideSummary[]> {
    const out: RideSummary[] = [];
    let offset: number | null = 0;
    while (offset !== null && out.length < 10000) {
      const r: Reply<{ items: RideSummary[]; next_offset: number | null }> = await this.get(`/v1/rides?limit=100&offset=${offset}`);
      out.push(...r.data.items);
      offset = r.data.next_offset ?? null;
    }
    return out;
  }
  getRide(id: string) { return this.get<Record<string, unknown>>(`/v1/rides/${encodeURIComponent(id)}`); }
  createRide(doc: unknown) { return this.post<Record<string, unknown>>("/v1/rides", doc); }
  /** PUT always carries the ETag the edit started from (a stale one answers 412). */
  updateRide(id: string, doc: unknown, etag: string) {
    if (!etag) throw new ApiError(428, "If-Match required", "no ETag for this ride: reload it");
    return this.request<Record<string, unknown>>("PUT", `/v1/rides/${encodeURIComponent(id)}`, { body: doc, ifMatch: etag });
  }
  deleteRide(id: string, etag: string) {
    if (!etag) throw new ApiError(428, "If-Match required", "no ETag for this ride: reload it");
    return this.request<null>("DELETE", `/v1/rides/${encodeURIComponent(id)}`, { ifMatch: etag });
  }

  // rigs, schemas, analysis -------------------------------------------------
  listRigs() { return this.get<RigSummary[]>("/v1/rigs"); }
  getRig(id: string) { return this.get<Record<string, unknown>>(`/v1/rigs/${encodeURIComponent(id)}`); }
  createRig(doc: unknown) { return this.post<Record<string, unknown>>("/v1/rigs", doc); }
  schema(kind: "ride" | "rig") { return this.get<Record<string, unknown>>(`/v1/schemas/${kind}`); }
  private schemas = new Map<string, Promise<Record<string, unknown> | null>>();
  /** The schema, fetched once per sign-in (null when the service does not give it). */
  cachedSchema(kind: "ride" | "rig"): Promise<Record<string, unknown> | null> {
    let p = this.schemas.get(kind);
    if (!p) { p = this.schema(kind).then((r) => r.data).catch(() => null); this.schemas.set(kind, p); }
    return p;
  }
  analysis<T>(what: "ik" | "fk" | "tensions" | "feasibility", body: unknown, signal?: AbortSignal) {
    return this.request<T>("POST", `/v1/analysis/${what}`, { body, signal, retries: 1 });
  }

  // jobs ---------------------------------------------------------------------
  compile(rideId: string) { return this.post<Job>(`/v1/rides/${encodeURIComponent(rideId)}/compile`); }
  workspace(rig: string, body: unknown) { return this.post<Job>(`/v1/rigs/${encodeURIComponent(rig)}/workspace`, body); }
  /** The job; with `waitS`, a long poll: the service answers when the job ends or after that many seconds. */
  job(id: string, signal?: AbortSignal, waitS = 0) {
    return this.get<Job>(`/v1/jobs/${encodeURIComponent(id)}${waitS > 0 ? `?wait_s=${waitS}` : ""}`, { signal });
  }
  jobs(query: string) { return this.get<Job[]>(`/v1/jobs?${query}`); }
  cancelJob(id: string) { return this.request<Job>("DELETE", `/v1/jobs/${encodeURIComponent(id)}`); }

  /** Until the job ends: long polls of `waitS` seconds (the end is seen within tens of milliseconds of it,
   * the progress in between refreshed each `waitS`), each answer given to `onUpdate`. */
  async waitJob(id: string, onUpdate: (j: Job) => void, signal?: AbortSignal, waitS = 0.5): Promise<Job> {
    for (;;) {
      const t0 = Date.now();
      const j = (await this.job(id, signal, waitS)).data;
      onUpdate(j);
      if (j.state === "succeeded" || j.state === "failed" || j.state === "cancelled") return j;
      // (an answer at once, from a proxy that drops the query, say: polled at 150 ms, not in a tight loop)
      if (Date.now() - t0 < 100) await sleep(150, signal);
    }
  }
}

/** The API key lives for the browser session only (sessionStorage: gone when the tab closes). */
export const session = {
  KEY: "vss.apiKey",
  get(): string | null { try { return sessionStorage.getItem(this.KEY); } catch { return null; } },
  set(key: string) { sessionStorage.setItem(this.KEY, key); },
  clear() { sessionStorage.removeItem(this.KEY); },
};
