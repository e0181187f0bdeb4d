import { useEffect, useMemo, useState } from "preact/hooks";
import { Api, ApiError, session } from "../api";
import { Editor } from "./Editor";
import { Library } from "./Library";
import { RigView } from "./RigView";
import { ShortcutsDialog } from "./Shortcuts";
import { toast, Toasts } from "./toast";

type Route = { page: "library" } | { page: "ride"; id: string } | { page: "rig"; id: string };

function parseHash(h: string): Route {
  const m = /^#\/(ride|rig)\/([^/?#]+)/.exec(h);
  if (m) return { page: m[1] as "ride" | "rig", id: decodeURIComponent(m[2]) };
  return { page: "library" };
}

export function navigate(to: string): void {
  if (location.hash !== to) location.hash = to;
}

function useRoute(): Route {
  const [r, setR] = useState(() => parseHash(location.hash));
  useEffect(() => {
    const on = () => setR(parseHash(location.hash));
    addEventListener("hashchange", on);
    return () => removeEventListener("hashchange", on);
  }, []);
  return r;
}

export function App() {
  const [key, setKey] = useState<string | null>(() => session.get());
  const [help, setHelp] = useState(false);
  const route = useRoute();
  const api = useMemo(() => {
    if (!key) return null;
    const a = new Api(key);
    a.onBusy = (s, n) => toast(`The service is busy: retrying in ${s.toFixed(0)} s (attempt ${n})`);
    return a;
  }, [key]);

  useEffect(() => { void api?.cachedSchema("ride"); }, [api]);

  useEffect(() => {
    const on = (e: KeyboardEvent) => {
      const tgt = e.target as HTMLElement;
      const typing = tgt && (tgt.tagName === "INPUT" || tgt.tagName === "TEXTAREA" || tgt.tagName === "SELECT" || tgt.isContentEditable);
      if (e.key === "?" && !typing) { e.preventDefault(); setHelp((h) => !h); }
      else if (e.key === "Escape") setHelp(false);
    };
    addEventListener("keydown", on);
    return () => removeEventListener("keydown", on);
  }, []);

  if (!api) return <><SignIn onKey={(k) => { session.set(k); setKey(k); }} /><Toasts /></>;

  const signOut = () => { session.clear(); setKey(null); };
  return (
    <>
      <header class="top">
        <span class="brand">VSS ride planner</span>
        <a href="#/">Library</a>
        <span class="spacer" />
        <button class="small" onClick={() => setHelp(true)} title="Keyboard shortcuts (?)">Shortcuts <kbd>?</kbd></button>
        <button class="small" onClick={signOut}>Sign out</button>
      </header>
      <main>
        {route.page === "library" && <Library api={api} onAuthError={signOut} />}
        {route.page === "ride" && <Editor key={route.id} api={api} id={route.id} />}
        {route.page === "rig" && <RigView key={route.id} api={api} id={route.id} />}
      </main>
      {help && <ShortcutsDialog onClose={() => setHelp(false)} />}
      <Toasts />
    </>
  );
}

function SignIn({ onKey }: { onKey: (k: string) => void }) {
  const [key, setKey] = useState("");
  const [err, setErr] = useState("");
  const [busy, setBusy] = useState(false);
  const submit = async (e: Event) => {
    e.preventDefault();
    const k = key.trim();
    if (!k) { setErr("Enter the API key `vss serve` printed at its first start (or VSS_BOOTSTRAP_API_KEY)."); return; }
    setBusy(true);
    setErr("");
    try {
      await new Api(k).get("/v1/rides?limit=1", { retries: 2 });
      onKey(k);
    } catch (x) {
      setErr(x instanceof ApiError && x.status === 401 ? "This API key is not known to the service." : (x as Error).message);
    } finally {
      setBusy(false);
    }
  };
  return (
    <form class="card signin" onSubmit={submit}>
      <h2>VSS ride planner</h2>
      <p class="muted">Sign in with an API key. It is kept for this browser tab only.</p>
      <label for="api-key">API key</label>
      <input id="api-key" type="password" autoComplete="off" value={key} onInput={(e) => setKey((e.target as HTMLInputElement).value)} placeholder="vss_…" autoFocus />
      {err && <p class="bad" role="alert">{err}</p>}
      <p><button class="primary" type="submit" disabled={busy}>Sign in</button></p>
    </form>
  );
}
