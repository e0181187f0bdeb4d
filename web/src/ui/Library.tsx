import { useEffect, useState } from "preact/hooks";
import { Api, ApiError, type RideSummary, type RigSummary } from "../api";
import { BLANK_RIDE, clone, stripIdentity, type RideDoc } from "../ride";
import { parseRide, TextError } from "../rideText";
import { navigate } from "./App";
import { pickFile } from "./hooks";
import { toast } from "./toast";

interface Sample { name: string; description: string; doc: RideDoc }

export function Library({ api, onAuthError }: { api: Api; onAuthError: () => void }) {
  const [rides, setRides] = useState<RideSummary[] | null>(null);
  const [rigs, setRigs] = useState<RigSummary[]>([]);
  const [samples, setSamples] = useState<Sample[]>([]);
  const [error, setError] = useState("");
  const [conflict, setConflict] = useState("");
  const [renaming, setRenaming] = useState<{ id: string; name: string } | null>(null);

  const load = async () => {
    setError("");
    setConflict("");
    try {
      const [r, g] = await Promise.all([api.listRides(), api.listRigs()]);
      setRides(r);
      setRigs(g.data);
    } catch (e) {
      if (e instanceof ApiError && e.status === 401) onAuthError();
      setError((e as Error).message);
    }
  };
  useEffect(() => {
    void load();
    fetch("/samples.json").then((r) => (r.ok ? r.json() : [])).then(setSamples).catch(() => setSamples([]));
  }, [api]);

  const create = async (doc: RideDoc) => {
    try {
      const r = await api.createRide(doc);
      navigate(`#/ride/${r.data.id}`);
    } catch (e) {
      const err = e as ApiError;
      setError(`Could not create the ride: ${err.detail ?? err.message}${err.errors?.length ? ` (${err.errors.map((x) => `${x.loc}: ${x.msg}`).join("; ")})` : ""}`);
    }
  };

  /** The current ETag of a ride, if it is still the revision the list shows (else a conflict). */
  const current = async (r: RideSummary): Promise<{ doc: Record<string, unknown>; etag: string } | null> => {
    const got = await api.getRide(r.id);
    if (Number(got.data.revision) !== r.revision) {
      setConflict(`“${r.name}” was changed elsewhere (now revision ${got.data.revision}, the list shows ${r.revision}).`);
      return null;
    }
    return { doc: got.data, etag: got.etag ?? "" };
  };

  const conflictOr = (e: unknown, what: string) => {
    if (e instanceof ApiError && (e.status === 412 || e.status === 428)) setConflict(`${what}: ${e.detail}`);
    else setError(`${what}: ${(e as Error).message}`);
  };

  const duplicate = async (r: RideSummary) => {
    try {
      const got = await api.getRide(r.id);
      const doc = stripIdentity(got.data);
      doc.name = `${doc.name} (copy)`.slice(0, 200);
      await api.createRide(doc);
      toast(`Duplicated “${r.name}”`);
      await load();
    } catch (e) { conflictOr(e, "Duplicate failed"); }
  };

  const rename = async (r: RideSummary, name: string) => {
    try {
      const cur = await current(r);
      if (!cur) return;
      const doc = stripIdentity(cur.doc);
      doc.name = name;
      await api.updateRide(r.id, doc, cur.etag);
      setRenaming(null);
      toast(`Renamed to “${name}”`);
      await load();
    } catch (e) { conflictOr(e, "Rename failed"); }
  };

  const remove = async (r: RideSummary) => {
    if (!confirm(`Delete the ride “${r.name}”? Its revisions and compiled tracks stay in the service's store, but the ride leaves the library.`)) return;
    try {
      const cur = await current(r);
      if (!cur) return;
      await api.deleteRide(r.id, cur.etag);
      toast(`Deleted “${r.name}”`);
      await load();
    } catch (e) { conflictOr(e, "Delete failed"); }
  };

  const importRide = async () => {
    const f = await pickFile(".yaml,.yml,.json");
    if (!f) return;
    try { await create(parseRide(f.text)); } catch (e) { setError(`${f.name}: ${e instanceof TextError && e.line ? `line ${e.line}: ` : ""}${(e as Error).message}`); }
  };

  const importRig = async () => {
    const f = await pickFile(".yaml,.yml,.json");
    if (!f) return;
    try {
      const doc = parseRide(f.text) as unknown;
      const r = await api.createRig(doc);
      toast(`Added rig “${(r.data as { name: string }).name}”`);
      await load();
    } catch (e) {
      const err = e as ApiError;
      setError(`${f.name}: ${err.message}${err.errors?.length ? ` (${err.errors.map((x) => `${x.loc}: ${x.msg}`).join("; ")})` : ""}`);
    }
  };

  return (
    <div class="library">
      <section class="card">
        <div class="row">
          <h2 style={{ margin: 0 }}>Rides</h2>
          <span class="spacer" />
          <button class="primary" onClick={() => create({ ...clone(BLANK_RIDE), name: `untitled ${new Date().toISOString().slice(0, 16).replace("T", " ")}` })}>New ride</button>
          <select aria-label="New from sample" value="" onChange={(e) => {
            const s = samples.find((x) => x.name === (e.target as HTMLSelectElement).value);
            if (s) void create({ ...clone(s.doc), name: `${s.doc.name}` });
          }}>
            <option value="">New from sample…</option>
            {samples.map((s) => <option key={s.name} value={s.name} title={s.description}>{s.name}</option>)}
          </select>
          <button onClick={importRide}>Import file…</button>
        </div>
        {error && <div class="banner error" role="alert">{error}<span class="spacer" /><button class="small" onClick={() => setError("")}>×</button></div>}
        {conflict && <div class="banner conflict" role="alert">{conflict}<span class="spacer" /><button class="small" onClick={load}>Reload</button></div>}
        {rides === null ? <p class="muted">Loading…</p> : rides.length === 0 ? <p class="muted">No rides yet: create one, start from a sample, or import a ride file.</p> : (
          <table class="list" aria-label="Rides">
            <thead><tr><th>Name</th><th>Rig</th><th>Keyframes</th><th>Revision</th><th>Updated</th><th /></tr></thead>
            <tbody>
              {rides.map((r) => (
                <tr key={r.id} data-ride={r.name}>
                  <td>
                    {renaming?.id === r.id ? (
                      <form class="row" onSubmit={(e) => { e.preventDefault(); void rename(r, renaming.name.trim()); }}>
                        <input type="text" aria-label="New name" value={renaming.name} autoFocus onInput={(e) => setRenaming({ id: r.id, name: (e.target as HTMLInputElement).value })}
                               onKeyDown={(e) => { if (e.key === "Escape") setRenaming(null); }} />
                        <button class="small" type="submit">OK</button>
                      </form>
                    ) : <a href={`#/ride/${r.id}`}>{r.name}</a>}
                    {r.description ? <div class="muted" style={{ fontSize: "11px" }}>{r.description}</div> : null}
                  </td>
                  <td>{r.rig}</td>
                  <td>{r.keyframes?.length ?? ""}</td>
                  <td>{r.revision}</td>
                  <td class="muted" style={{ whiteSpace: "nowrap" }}>{new Date(r.updated + (/[zZ+]/.test(r.updated.slice(-6)) ? "" : "Z")).toLocaleString(undefined, { dateStyle: "short", timeStyle: "short" })}</td>
                  <td class="row" style={{ justifyContent: "flex-end", flexWrap: "nowrap" }}>
                    <button class="small" onClick={() => navigate(`#/ride/${r.id}`)}>Open</button>
                    <button class="small" onClick={() => duplicate(r)}>Duplicate</button>
                    <button class="small" onClick={() => setRenaming({ id: r.id, name: r.name })}>Rename</button>
                    <button class="small danger" onClick={() => remove(r)}>Delete</button>
                  </td>
                </tr>
              ))}
            </tbody>
          </table>
        )}
      </section>
      <section class="card">
        <div class="row">
          <h2 style={{ margin: 0 }}>Rigs</h2>
          <span class="spacer" />
          <button onClick={importRig}>Add rig file…</button>
        </div>
        <table class="list" aria-label="Rigs">
          <thead><tr><th>Name</th><th>Cables</th><th /></tr></thead>
          <tbody>
            {rigs.map((g) => (
              <tr key={g.id}>
                <td><a href={`#/rig/${g.id}`}>{g.name}</a> {g.builtin && <span class="muted">(built-in)</span>}</td>
                <td>{g.cables}</td>
                <td><button class="small" onClick={() => navigate(`#/rig/${g.id}`)}>3-D &amp; workspace</button></td>
              </tr>
            ))}
          </tbody>
        </table>
      </section>
    </div>
  );
}
