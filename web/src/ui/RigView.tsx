import { useEffect, useMemo, useState } from "preact/hooks";
import { Probe } from "../analysis";
import type { Api } from "../api";
import { RigModel, type RigDoc } from "../geometry";
import { SceneView } from "./SceneView";

/** A rig in 3-D with a probe pose to move around (statics live) and its workspace map. */
export function RigView({ api, id }: { api: Api; id: string }) {
  const [rig, setRig] = useState<RigModel | null>(null);
  const [err, setErr] = useState("");
  const [pose, setPose] = useState<number[] | null>(null);
  const probe = useMemo(() => new Probe(api), [api]);
  useEffect(() => {
    api.getRig(id).then((r) => {
      const m = new RigModel(r.data as unknown as RigDoc);
      setRig(m);
      setPose([...m.homePose]);
    }).catch((e) => setErr((e as Error).message));
  }, [id]);
  useEffect(() => { if (pose) probe.request(id, pose, 0); }, [pose?.join(","), id]);
  if (err) return <div class="banner error" role="alert">Rig {id}: {err}</div>;
  const d = rig?.doc;
  return (
    <div class="editor">
      <div class="toolbar">
        <a href="#/">← Library</a>
        <span class="name">{d?.name ?? id}</span>
        <span class="muted">{d ? `${rig!.n} cables · ${d.mass_kg ?? "?"} kg · tension ${d.limits?.tension_min_N}–${d.limits?.tension_max_N} N · length ${d.limits?.length_min_m}–${d.limits?.length_max_m} m` : ""}</span>
        <span class="spacer" />
        {pose && <span class="mono">probe pose {pose.map((v) => v.toFixed(3)).join(", ")}</span>}
        {rig && <button class="small" onClick={() => setPose([...rig.homePose])}>Home pose</button>}
      </div>
      <div class="left">
        <div class="card scroll">
          <h3>{d?.name}</h3>
          <p class="muted">{String(d?.description ?? "")}</p>
          <p>Move the probe pose with the gizmo: the readout shows its cable lengths, the bounded tension distribution and the exact static tension margin. <b>Workspace…</b> maps the wrench-feasible, interference-free positions at one orientation (a job on the service).</p>
          {d && <pre class="report">{JSON.stringify({ limits: d.limits, home_pose: d.home_pose, safety: d.safety }, null, 1)}</pre>}
        </div>
      </div>
      <div class="view3d">
        <SceneView api={api} rig={rig} rigRef={id} defaultMargin={0} onScene={() => undefined}
                   ghost={{ pose, editable: true, probe, label: "Probe pose" }}
                   onGhostMove={(p) => setPose(p)} />
      </div>
    </div>
  );
}
