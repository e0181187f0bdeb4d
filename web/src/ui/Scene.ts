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
  plate: THREE.Mesh;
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
  onGhostMove: ((pose: number[]) => void) | null = null;
  onGhostDrag: ((dragging: boolean) => void) | null = null;
  private settingGhost = false;

  constructor(readonly container: HTMLElement) {
    this.renderer = new THREE.WebGLRenderer({ antialias: true, alpha: false, powerPreference: "high-performance" });
    this.renderer.setPixelRatio(Math.min(2, window.devicePixelRatio || 1));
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
    const size = Math.max(x1 - x0, y1 - y0) * 1.35 + 1;
    const grid = new THREE.GridHelper(size, Math.round(size * 2), 0x9aa4b2, 0xd0d6de);
    grid.rotation.x = Math.PI / 2;
    grid.position.set((x0 + x1) / 2, (y0 + y1) / 2, rig.floorZ);
    this.fixed.add(grid);
    const floor = new THREE.Mesh(new THREE.PlaneGeometry(size, size), new THREE.MeshLambertMaterial({ color: 0xe4e8ee }));
    floor.position.set((x0 + x1) / 2, (y0 + y1) / 2, rig.floorZ - 0.002);
    this.fixed.add(floor);
    const ceil = new THREE.Mesh(
      new THREE.PlaneGeometry(x1 - x0 + 0.6, y1 - y0 + 0.6),
      new THREE.MeshBasicMaterial({ color: 0x8fa3bf, transparent: true, opacity: 0.12, side: THREE.DoubleSide, depthWrite: false }),
    );
    ceil.position.set((x0 + x1) / 2, (y0 + y1) / 2, rig.ceilingZ);
    this.fixed.add(ceil);
    const sphere = new THREE.SphereGeometry(0.05, 16, 10);
    const anchorMat = new THREE.MeshLambertMaterial({ color: 0x38414d });
    const seen = new Set<string>();
    const top: THREE.Vector3[] = [];
    for (const a of rig.anchors) {
      const k = a.map((v) => v.toFixed(4)).join(",");
      if (seen.has(k)) continue;
      seen.add(k);
      const m = new THREE.Mesh(sphere, anchorMat);
      m.position.set(a[0], a[1], a[2]);
      this.fixed.add(m);
      if (Math.abs(a[2] - rig.ceilingZ) < 1e-6) top.push(new THREE.Vector3(a[0], a[1], a[2]));
    }
    if (top.length >= 3) {
      const outline = new THREE.LineLoop(new THREE.BufferGeometry().setFromPoints(top), new THREE.LineBasicMaterial({ color: 0x6b7789 }));
      this.fixed.add(outline);
    }
    this.fixed.add(new THREE.AxesHelper(0.5));
    if (this.body) { this.scene.remove(this.body.group, this.body.cables); }
    if (this.ghost) { this.gizmo.detach(); this.scene.remove(this.ghost.group, this.ghost.cables); }
    this.body = this.makeBody(rig, false);
    this.ghost = this.makeBody(rig, true);
    this.body.group.visible = this.body.cables.visible = false;
    this.ghost.group.visible = this.ghost.cables.visible = false;
    this.resize();
    this.requestRender();
  }

  private makeBody(rig: RigModel, ghost: boolean): Body {
    const group = new THREE.Group();
    const bx = rig.box;
    const boxMat = new THREE.MeshLambertMaterial({ color: ghost ? 0x58a6ff : 0x9aa7b8, transparent: true, opacity: ghost ? 0.35 : 0.75, depthWrite: !ghost });
    const geo = new THREE.BoxGeometry(2 * bx.half_extents_m[0], 2 * bx.half_extents_m[1], 2 * bx.half_extents_m[2]);
    const box = new THREE.Mesh(geo, boxMat);
    box.position.set(bx.center_m[0], bx.center_m[1], bx.center_m[2]);
    group.add(box);
    const edges = new THREE.LineSegments(new THREE.EdgesGeometry(geo), new THREE.LineBasicMaterial({ color: ghost ? 0x1f6feb : 0x39424e }));
    edges.position.copy(box.position);
    group.add(edges);
    // the platform plate through the attachment points in the platform plane
    const pts = rig.attachments.filter((a) => Math.abs(a[2]) < 1e-6);
    const uniq: number[][] = [];
    for (const p of pts) if (!uniq.some((u) => Math.hypot(u[0] - p[0], u[1] - p[1]) < 1e-6)) uniq.push(p);
    uniq.sort((a, b) => Math.atan2(a[1], a[0]) - Math.atan2(b[1], b[0]));
    const shape = new THREE.Shape(uniq.map((p) => new THREE.Vector2(p[0], p[1])));
    const plate = new THREE.Mesh(new THREE.ShapeGeometry(shape), new THREE.MeshLambertMaterial({ color: ghost ? 0x58a6ff : 0x6e7b8c, transparent: true, opacity: ghost ? 0.3 : 0.9, side: THREE.DoubleSide, depthWrite: !ghost }));
    group.add(plate);
    // lower attachment(s) below the plate
    const low = rig.attachments.filter((a) => a[2] < -1e-6);
    if (low.length) {
      const v: THREE.Vector3[] = [];
      for (const a of low) v.push(new THREE.Vector3(0, 0, 0), new THREE.Vector3(a[0], a[1], a[2]));
      group.add(new THREE.LineSegments(new THREE.BufferGeometry().setFromPoints(v), new THREE.LineBasicMaterial({ color: ghost ? 0x1f6feb : 0x39424e })));
    }
    // forward (+x) marker and the rider point
    const arrow = new THREE.ArrowHelper(new THREE.Vector3(1, 0, 0), new THREE.Vector3(0, 0, 0.02), 0.45, ghost ? 0x1f6feb : 0xcf222e, 0.1, 0.06);
    group.add(arrow);
    const head = new THREE.Mesh(new THREE.SphereGeometry(0.035, 12, 8), new THREE.MeshLambertMaterial({ color: 0xe08a00 }));
    head.position.set(rig.riderPoint[0], rig.riderPoint[1], rig.riderPoint[2]);
    group.add(head);
    const lg = new LineSegmentsGeometry();
    lg.setPositions(new Float32Array(rig.n * 6));
    lg.setColors(new Float32Array(rig.n * 6).fill(0.5));
    const mat = new LineMaterial({ linewidth: ghost ? 2 : 3.5, vertexColors: true, transparent: ghost, opacity: ghost ? 0.75 : 1, dashed: false });
    const cables = new LineSegments2(lg, mat);
    cables.frustumCulled = false;
    this.scene.add(group, cables);
    return { group, cables, box, boxMat, edges, plate };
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
    if (!pose) {
      g.group.visible = g.cables.visible = false;
      this.gizmo.detach();
      this.requestRender();
      return;
    }
    this.settingGhost = true;
    const R = rotationFromEulerZYX(pose[3], pose[4], pose[5]);
    this.placeBody(g, pose, R, null, tensions, tmin, tmax);
    g.boxMat.color.set(feasible === false ? 0xd9342b : 0x58a6ff);
    (g.plate.material as THREE.MeshLambertMaterial).color.set(feasible === false ? 0xd9342b : 0x58a6ff);
    (g.edges.material as THREE.LineBasicMaterial).color.set(feasible === false ? 0xcf222e : 0x1f6feb);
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
