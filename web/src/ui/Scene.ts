// The 3-D view (three.js, WebGL): floor and ceiling, anchors, the nine cables coloured by
// tension, the cockpit box; the selected keyframe as a translucent ghost with a transform
// gizmo; the compiled track's pose at the playhead; the path; the workspace map as voxels.
// Renders on demand (a change, a camera move, a playback frame), not continuously.

import * as THREE from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
import { TransformControls } from "three/examples/jsm/controls/TransformControls.js";
import { LineMaterial } from "three/examples/jsm/lines/LineMaterial.js";
import { LineSegments2 } from "three/examples/jsm/lines/LineSegments2.js";
import { LineSegmentsGeometry } from "three/examples/jsm/lines/LineSegmentsGeometry.js";
import { eulerZYXFromRotation, quatFromRotation, rotationFromEulerZYX, rotationFromQuat, type Mat3, type RigModel } from "../geometry";

function glRenderer(): string {
  try {
    const gl = document.createElement("canvas").getContext("webgl");
    if (!gl) return "";
    const ext = gl.getExtension("WEBGL_debug_renderer_info");
    const name = String(gl.getParameter(ext ? ext.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
    gl.getExtension("WEBGL_lose_context")?.loseContext();
    return name;
  } catch {
    return "";
  }
}

/** Tension → colour: blue at t_min, green, yellow, red at t_max; magenta outside [t_min, t_max]. */
export function tensionColor(t: number | null | undefined, tmin: number, tmax: number): [number, number, number] {
  if (t === null || t === undefined || !Number.isFinite(t)) return [0.55, 0.58, 0.62];
  if (t < tmin - 1e-6 || t > tmax + 1e-6) return [0.9, 0.1, 0.85];
  const stops: [number, [number, number, number]][] = [[0, [0.17, 0.42, 0.85]], [0.33, [0.18, 0.7, 0.42]], [0.66, [0.9, 0.76, 0.16]], [1, [0.85, 0.2, 0.17]]];
  const u = Math.max(0, Math.min(1, (t - tmin) / Math.max(1e-9, tmax - tmin)));
  for (let i = 1; i < stops.length; i++) {
    if (u <= stops[i][0]) {
      const [u0, c0] = stops[i - 1], [u1, c1] = stops[i];
      const f = (u - u0) / (u1 - u0);
      return [c0[0] + f * (c1[0] - c0[0]), c0[1] + f * (c1[1] - c0[1]), c0[2] + f * (c1[2] - c0[2])];
    }
  }
  return stops[stops.length - 1][1];
}

interface Body {
  group: THREE.Group;
  cables: LineSegments2;
  box: THREE.Mesh;
  boxMat: THREE.MeshLambertMaterial;
  edges: THREE.LineSegments;
}


export interface WorkspaceVoxels {
  bounds: number[][]; // [[x0, x1], [y0, y1], [z0, z1]]
  grid: number[]; // nx, ny, nz
  feasible: Uint8Array | null; // unpacked, C order (x, y, z); null: only the extent is known
  extent: number[][] | null;
}

export class Scene {
  readonly renderer: THREE.WebGLRenderer;
  readonly scene = new THREE.Scene();
  readonly camera: THREE.PerspectiveCamera;
  readonly controls: OrbitControls;
  readonly gizmo: TransformControls;
  private rig: RigModel | null = null;
  private fixed = new THREE.Group();
  private body: Body | null = null; // the track's platform
  private ghost: Body | null = null; // the selected keyframe
  private path: THREE.Line | null = null;
  private points: THREE.Points | null = null;
  private voxels: THREE.Object3D | null = null;
  private needs = false;
  private raf = 0;
  private ro: ResizeObserver;
  renders = 0;
  readonly software: boolean;
  private basePixelRatio = 1;
  private scale = 1; // resolution scale while playing
  private slow = 0;
  private fast = 0;
  onGhostMove: ((pose: number[]) => void) | null = null;
  onGhostDrag: ((dragging: boolean) => void) | null = null;
  private settingGhost = false;
  private playing = false;
  private ghostShown = false;

  constructor(readonly container: HTMLElement) {
    // A software rasterizer (SwiftShader: headless Chromium, VMs) pays for every pixel: no MSAA
    // there, and the resolution adapts while playing (see `frameTook`).
    this.software = /swiftshader|llvmpipe|software/i.test(glRenderer());
    this.renderer = new THREE.WebGLRenderer({ antialias: !this.software, alpha: false, powerPreference: "high-performance" });
    this.basePixelRatio = Math.min(2, window.devicePixelRatio || 1);
    this.renderer.setPixelRatio(this.basePixelRatio);
    this.renderer.setClearColor(0xf3f5f8);
    container.appendChild(this.renderer.domElement);
    this.renderer.domElement.setAttribute("aria-label", "3-D view of the rig");
    this.renderer.domElement.dataset.testid = "scene";
    this.camera = new THREE.PerspectiveCamera(40, 1, 0.05, 100);
    this.camera.up.set(0, 0, 1);
    this.camera.position.set(5.2, -6.4, 3.6);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.target.set(0, 0, 1.4);
    this.controls.update();
    this.controls.addEventListener("change", () => this.requestRender());
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8090a0, 2.2));
    const sun = new THREE.DirectionalLight(0xffffff, 1.4);
    sun.position.set(3, -4, 8);
    this.scene.add(sun);
    this.scene.add(this.fixed);
    this.gizmo = new TransformControls(this.camera, this.renderer.domElement);
    this.gizmo.setSize(0.8);
    this.gizmo.addEventListener("change", () => this.requestRender());
    this.gizmo.addEventListener("dragging-changed", (e) => {
      const dragging = (e as unknown as { value: boolean }).value;
      this.controls.enabled = !dragging;
      this.onGhostDrag?.(dragging);
    });
    this.gizmo.addEventListener("objectChange", () => {
      if (this.settingGhost || !this.ghost) return;
      const g = this.ghost.group;
      const q = g.quaternion;
      const R = rotationFromQuat(q.x, q.y, q.z, q.w);
      const e = eulerZYXFromRotation(R);
      const r = (v: number, s: number) => Math.round(v / s) * s;
      this.onGhostMove?.([r(g.position.x, 1e-4), r(g.position.y, 1e-4), r(g.position.z, 1e-4), r(e[0], 0.01), r(e[1], 0.01), r(e[2], 0.01)].map((v) => Number(v.toFixed(4))));
    });
    this.scene.add(this.gizmo.getHelper());
    this.ro = new ResizeObserver(() => this.resize());
    this.ro.observe(container);
    this.resize();
  }

  dispose(): void {
    cancelAnimationFrame(this.raf);
    this.ro.disconnect();
    this.gizmo.dispose();
    this.controls.dispose();
    this.renderer.dispose();
    this.renderer.domElement.remove();
  }

  private resize(): void {
    const w = Math.max(50, this.container.clientWidth), h = Math.max(50, this.container.clientHeight);
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    for (const b of [this.body, this.ghost]) if (b) (b.cables.material as LineMaterial).resolution.set(w, h);
    this.renderNow();
  }

  /**
   * Playback reports each frame's interval [ms]: when frames take longer than 1/60 s the view
   * renders at a lower resolution (down to 50 %), and climbs back when there is time to spare;
   * `still()` restores the full resolution when playback stops.
   */
  frameTook(ms: number): void {
    if (ms > 19) { this.slow++; this.fast = 0; } else if (ms < 17.5) { this.fast++; this.slow = 0; }
    let s = this.scale;
    if (this.slow >= 6 && s > 0.5) { s = Math.max(0.5, s * 0.8); this.slow = 0; }
    else if (this.fast >= 90 && s < 1) { s = Math.min(1, s * 1.15); this.fast = 0; }
    if (s !== this.scale) this.setScale(s);
  }

  /** While playing, the editing aids (ghost, gizmo) step aside: the track's platform is the view. */
  setPlaying(on: boolean): void {
    if (this.playing === on) return;
    this.playing = on;
    if (this.ghost) {
      const show = !on && this.ghostShown;
      this.ghost.group.visible = this.ghost.cables.visible = show;
    }
    this.gizmo.getHelper().visible = !on;
    if (this.points) this.points.visible = !on;
    if (!on) this.still();
    this.requestRender();
  }

  still(): void {
    this.slow = this.fast = 0;
    if (this.scale !== 1) { this.setScale(1); this.renderNow(); }
  }

  get resolutionScale(): number { return this.scale; }

  private setScale(s: number): void {
    this.scale = s;
    this.renderer.setPixelRatio(this.basePixelRatio * s);
    this.resize();
  }

  requestRender(): void {
    if (this.needs) return;
    this.needs = true;
    this.raf = requestAnimationFrame(() => { this.needs = false; this.renderNow(); });
  }

  renderNow(): void {
    this.renderer.render(this.scene, this.camera);
    this.renders++;
  }

  setRig(rig: RigModel): void {
    if (this.rig === rig) return;
    this.rig = rig;
    this.fixed.clear();
    const [x0, x1, y0, y1] = rig.footprint();
    // one line set (a 1 m floor grid over the footprint, the ceiling anchors' outline, the axes of
    // {B}) and the anchors: two draw calls (a filled floor cost a software rasterizer ~10 ms a frame)
    const gx0 = Math.floor(x0 - 0.5), gx1 = Math.ceil(x1 + 0.5), gy0 = Math.floor(y0 - 0.5), gy1 = Math.ceil(y1 + 0.5);
    const v: number[] = [];
    const c: number[] = [];
    const seg = (p: number[], q: number[], hex: number) => { const k = new THREE.Color(hex); v.push(...p, ...q); c.push(k.r, k.g, k.b, k.r, k.g, k.b); };
    const fz = rig.floorZ;
    for (let x = gx0; x <= gx1; x++) seg([x, gy0, fz], [x, gy1, fz], 0xc3cad3);
    for (let y = gy0; y <= gy1; y++) seg([gx0, y, fz], [gx1, y, fz], 0xc3cad3);
    seg([0, 0, fz + 0.001], [0.5, 0, fz + 0.001], 0xd62728);
    seg([0, 0, fz + 0.001], [0, 0.5, fz + 0.001], 0x2ca02c);
    seg([0, 0, fz], [0, 0, fz + 0.5], 0x1f77b4);
    const seen = new Set<string>();
    const top: number[][] = [];
    const uniq: number[][] = [];
    for (const a of rig.anchors) {
      const k = a.map((x) => x.toFixed(4)).join(",");
      if (seen.has(k)) continue;
      seen.add(k);
      uniq.push(a);
      if (Math.abs(a[2] - rig.ceilingZ) < 1e-6) top.push(a);
    }
    const cx = (x0 + x1) / 2, cy = (y0 + y1) / 2;
    top.sort((p, q) => Math.atan2(p[1] - cy, p[0] - cx) - Math.atan2(q[1] - cy, q[0] - cx));
    if (top.length >= 3) top.forEach((p, i) => seg(p, top[(i + 1) % top.length], 0x6b7789));
    const lines = new THREE.BufferGeometry();
    lines.setAttribute("position", new THREE.Float32BufferAttribute(v, 3));
    lines.setAttribute("color", new THREE.Float32BufferAttribute(c, 3));
    this.fixed.add(new THREE.LineSegments(lines, new THREE.LineBasicMaterial({ vertexColors: true })));
    const anchors = new THREE.InstancedMesh(new THREE.SphereGeometry(0.05, 12, 8), new THREE.MeshLambertMaterial({ color: 0x38414d }), uniq.length);
    uniq.forEach((a, i) => anchors.setMatrixAt(i, new THREE.Matrix4().makeTranslation(a[0], a[1], a[2])));
    this.fixed.add(anchors);
    if (this.body) { this.scene.remove(this.body.group, this.body.cables); }
    if (this.ghost) { this.gizmo.detach(); this.scene.remove(this.ghost.group, this.ghost.cables); }
    this.body = this.makeBody(rig, false);
    this.ghost = this.makeBody(rig, true);
    this.body.group.visible = this.body.cables.visible = false;
    this.ghost.group.visible = this.ghost.cables.visible = false;
    this.resize();
    this.requestRender();
  }

  /**
   * A platform in two draw calls (SwiftShader, headless Chromium's WebGL, pays 1–4 ms per draw):
   * the cockpit box and one line set (box edges, the plate's outline, the lower attachments, the
   * forward arrow, a cross at the rider point); plus the nine cables in one instanced draw.
   */
  private makeBody(rig: RigModel, ghost: boolean): Body {
    const group = new THREE.Group();
    const bx = rig.box;
    const boxMat = new THREE.MeshLambertMaterial({ color: ghost ? 0x58a6ff : 0x9aa7b8, transparent: ghost, opacity: ghost ? 0.35 : 1, depthWrite: !ghost });
    const geo = new THREE.BoxGeometry(2 * bx.half_extents_m[0], 2 * bx.half_extents_m[1], 2 * bx.half_extents_m[2]);
    geo.translate(bx.center_m[0], bx.center_m[1], bx.center_m[2]);
    const box = new THREE.Mesh(geo, boxMat);
    group.add(box);
    const v: number[] = [];
    const c: number[] = [];
    const ink = new THREE.Color(ghost ? 0x1f6feb : 0x39424e), fwd = new THREE.Color(ghost ? 0x1f6feb : 0xcf222e), head = new THREE.Color(0xe08a00);
    const seg = (p: number[], q: number[], col: THREE.Color) => { v.push(...p, ...q); c.push(col.r, col.g, col.b, col.r, col.g, col.b); };
    const e = new THREE.EdgesGeometry(geo).getAttribute("position");
    for (let i = 0; i < e.count; i += 2) seg([e.getX(i), e.getY(i), e.getZ(i)], [e.getX(i + 1), e.getY(i + 1), e.getZ(i + 1)], ink);
    for (const a of rig.attachments.filter((x) => x[2] < -1e-6)) seg([0, 0, 0], a, ink);
    seg([0, 0, 0.02], [0.45, 0, 0.02], fwd);
    seg([0.45, 0, 0.02], [0.37, 0.05, 0.02], fwd);
    seg([0.45, 0, 0.02], [0.37, -0.05, 0.02], fwd);
    // the platform plate: the outline through the attachment points in the platform plane
    const pts: number[][] = [];
    for (const p of rig.attachments) if (Math.abs(p[2]) < 1e-6 && !pts.some((u) => Math.hypot(u[0] - p[0], u[1] - p[1]) < 1e-6)) pts.push(p);
    pts.sort((p, q) => Math.atan2(p[1], p[0]) - Math.atan2(q[1], q[0]));
    if (pts.length >= 3) pts.forEach((p, i) => seg(p, pts[(i + 1) % pts.length], ink));
    const [rx, ry, rz] = rig.riderPoint, h = 0.05;
    seg([rx - h, ry, rz], [rx + h, ry, rz], head); seg([rx, ry - h, rz], [rx, ry + h, rz], head); seg([rx, ry, rz - h], [rx, ry, rz + h], head);
    const lg0 = new THREE.BufferGeometry();
    lg0.setAttribute("position", new THREE.Float32BufferAttribute(v, 3));
    lg0.setAttribute("color", new THREE.Float32BufferAttribute(c, 3));
    const edges = new THREE.LineSegments(lg0, new THREE.LineBasicMaterial({ vertexColors: true }));
    group.add(edges);
    const lg = new LineSegmentsGeometry();
    lg.setPositions(new Float32Array(rig.n * 6));
    lg.setColors(new Float32Array(rig.n * 6).fill(0.5));
    const mat = new LineMaterial({ linewidth: ghost ? 2 : 3.5, vertexColors: true, transparent: ghost, opacity: ghost ? 0.75 : 1, dashed: false });
    const cables = new LineSegments2(lg, mat);
    cables.frustumCulled = false;
    this.scene.add(group, cables);
    return { group, cables, box, boxMat, edges };
  }

  private placeBody(b: Body, p: ArrayLike<number>, R: Mat3, quat: [number, number, number, number] | null, tensions: ArrayLike<number> | null, tmin: number, tmax: number, bad = false) {
    const rig = this.rig!;
    b.group.position.set(p[0], p[1], p[2]);
    const q = quat ?? quatFromRotation(R);
    b.group.quaternion.set(q[0], q[1], q[2], q[3]);
    const att = rig.attachmentsWorld(p, R);
    const geo = b.cables.geometry as LineSegmentsGeometry;
    const start = geo.getAttribute("instanceStart") as THREE.InterleavedBufferAttribute;
    const pos = start.data.array as Float32Array;
    const colAttr = geo.getAttribute("instanceColorStart") as THREE.InterleavedBufferAttribute;
    const col = colAttr.data.array as Float32Array;
    for (let i = 0; i < rig.n; i++) {
      const a = rig.anchors[i], q2 = att[i];
      pos.set([a[0], a[1], a[2], q2[0], q2[1], q2[2]], 6 * i);
      const c = bad ? [0.85, 0.2, 0.17] : tensionColor(tensions ? tensions[i] : null, tmin, tmax);
      col.set([c[0], c[1], c[2], c[0], c[1], c[2]], 6 * i);
    }
    start.data.needsUpdate = true;
    colAttr.data.needsUpdate = true;
    b.group.visible = b.cables.visible = true;
  }

  /** The selected keyframe's ghost pose (m, deg); tensions colour its cables; `feasible` false paints it red. */
  setGhost(pose: number[] | null, tensions: number[] | null, feasible: boolean | null, tmin: number, tmax: number, editable: boolean): void {
    if (!this.rig || !this.ghost) return;
    const g = this.ghost;
    this.ghostShown = !!pose;
    if (!pose) {
      g.group.visible = g.cables.visible = false;
      this.gizmo.detach();
      this.requestRender();
      return;
    }
    this.settingGhost = true;
    const R = rotationFromEulerZYX(pose[3], pose[4], pose[5]);
    this.placeBody(g, pose, R, null, tensions, tmin, tmax);
    if (this.playing) g.group.visible = g.cables.visible = false;
    g.boxMat.color.set(feasible === false ? 0xd9342b : 0x58a6ff);
    const em = g.edges.material as THREE.LineBasicMaterial;
    if (em.vertexColors !== (feasible !== false)) { em.vertexColors = feasible !== false; em.needsUpdate = true; }
    em.color.set(feasible === false ? 0xcf222e : 0xffffff);
    if (editable) { if (this.gizmo.object !== g.group) this.gizmo.attach(g.group); } else this.gizmo.detach();
    this.settingGhost = false;
    this.requestRender();
  }

  /** The compiled track's platform at one sample (position, quaternion x y z w, tensions). */
  setTrackPose(p: ArrayLike<number> | null, q?: ArrayLike<number>, tensions?: ArrayLike<number>, tmin = 0, tmax = 1, render = true): void {
    if (!this.rig || !this.body) return;
    if (!p || !q) {
      this.body.group.visible = this.body.cables.visible = false;
    } else {
      const R = rotationFromQuat(q[0], q[1], q[2], q[3]);
      this.placeBody(this.body, p, R, [q[0], q[1], q[2], q[3]], tensions ?? null, tmin, tmax);
    }
    if (render) this.renderNow(); else this.requestRender();
  }

  setGizmoMode(mode: "translate" | "rotate"): void {
    this.gizmo.setMode(mode);
    this.gizmo.setSpace(mode === "rotate" ? "local" : "world");
    this.requestRender();
  }

  /** The track's path of P (already decimated) and the keyframe positions. */
  setPath(xyz: Float32Array | null, keyframes: number[][], selected: number | null): void {
    if (this.path) { this.scene.remove(this.path); this.path.geometry.dispose(); this.path = null; }
    if (xyz && xyz.length >= 6) {
      const g = new THREE.BufferGeometry();
      g.setAttribute("position", new THREE.BufferAttribute(xyz, 3));
      this.path = new THREE.Line(g, new THREE.LineBasicMaterial({ color: 0x8250df, transparent: true, opacity: 0.6 }));
      this.scene.add(this.path);
    }
    if (this.points) { this.scene.remove(this.points); this.points.geometry.dispose(); this.points = null; }
    if (keyframes.length) {
      const g = new THREE.BufferGeometry();
      const pos = new Float32Array(keyframes.length * 3), col = new Float32Array(keyframes.length * 3);
      keyframes.forEach((p, i) => {
        pos.set([p[0], p[1], p[2]], 3 * i);
        col.set(i === selected ? [0.9, 0.5, 0] : [0.12, 0.43, 0.92], 3 * i);
      });
      g.setAttribute("position", new THREE.BufferAttribute(pos, 3));
      g.setAttribute("color", new THREE.BufferAttribute(col, 3));
      this.points = new THREE.Points(g, new THREE.PointsMaterial({ size: 7, sizeAttenuation: false, vertexColors: true }));
      this.points.visible = !this.playing;
      this.scene.add(this.points);
    }
    this.requestRender();
  }

  /** The workspace map: feasible cells on the map's boundary as translucent boxes (or its extent). */
  setWorkspace(ws: WorkspaceVoxels | null): void {
    if (this.voxels) { this.scene.remove(this.voxels); this.voxels = null; }
    if (!ws) { this.requestRender(); return; }
    const [nx, ny, nz] = ws.grid;
    const d = ws.bounds.map((b, i) => (b[1] - b[0]) / ws.grid[i]);
    const centre = (i: number, k: number) => ws.bounds[k][0] + (i + 0.5) * d[k];
    if (ws.feasible) {
      const f = ws.feasible;
      const at = (i: number, j: number, k: number) => (i < 0 || j < 0 || k < 0 || i >= nx || j >= ny || k >= nz ? 0 : f[(i * ny + j) * nz + k]);
      const shell: number[][] = [];
      for (let i = 0; i < nx; i++) for (let j = 0; j < ny; j++) for (let k = 0; k < nz; k++) {
        if (!at(i, j, k)) continue;
        if (at(i - 1, j, k) && at(i + 1, j, k) && at(i, j - 1, k) && at(i, j + 1, k) && at(i, j, k - 1) && at(i, j, k + 1)) continue;
        shell.push([centre(i, 0), centre(j, 1), centre(k, 2)]);
      }
      const geo = new THREE.BoxGeometry(d[0] * 0.92, d[1] * 0.92, d[2] * 0.92);
      const mat = new THREE.MeshLambertMaterial({ color: 0x2fb3a3, transparent: true, opacity: 0.18, depthWrite: false });
      const mesh = new THREE.InstancedMesh(geo, mat, Math.max(1, shell.length));
      const m = new THREE.Matrix4();
      shell.forEach((c, n) => { m.makeTranslation(c[0], c[1], c[2]); mesh.setMatrixAt(n, m); });
      mesh.count = shell.length;
      mesh.instanceMatrix.needsUpdate = true;
      this.voxels = mesh;
    } else if (ws.extent) {
      const e = ws.extent;
      const geo = new THREE.BoxGeometry(e[0][1] - e[0][0] + d[0], e[1][1] - e[1][0] + d[1], e[2][1] - e[2][0] + d[2]);
      const box = new THREE.LineSegments(new THREE.EdgesGeometry(geo), new THREE.LineBasicMaterial({ color: 0x2fb3a3 }));
      box.position.set((e[0][0] + e[0][1]) / 2, (e[1][0] + e[1][1]) / 2, (e[2][0] + e[2][1]) / 2);
      this.voxels = box;
    }
    if (this.voxels) this.scene.add(this.voxels);
    this.requestRender();
  }

  /** Cells drawn by the workspace map (0 without one). */
  get voxelCount(): number {
    return this.voxels instanceof THREE.InstancedMesh ? this.voxels.count : this.voxels ? 1 : 0;
  }

  frame(): void {
    if (!this.rig) return;
    const [x0, x1, y0, y1] = this.rig.footprint();
    const c = new THREE.Vector3((x0 + x1) / 2, (y0 + y1) / 2, (this.rig.floorZ + this.rig.ceilingZ) / 2);
    const r = Math.max(x1 - x0, y1 - y0, this.rig.ceilingZ - this.rig.floorZ);
    this.controls.target.copy(c);
    this.camera.position.set(c.x + 1.1 * r, c.y - 1.35 * r, c.z + 0.55 * r);
    this.controls.update();
    this.requestRender();
  }
}
