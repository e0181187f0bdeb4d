// Rigid-body math of the rig, the planner's conventions (README "Conventions"):
// {B} z up; pose = [x, y, z, alpha, beta, gamma] in metres and degrees, Z-Y-X Euler angles,
// R = Rz(alpha) · Ry(beta) · Rx(gamma); quaternions [x, y, z, w]. Matrices are row-major
// number[9]: R[3 * row + col].

export type Vec3 = [number, number, number];
export type Mat3 = number[]; // 9, row-major
export type Quat = [number, number, number, number]; // x, y, z, w

const D2R = Math.PI / 180;

export function rotationFromEulerZYX(alphaDeg: number, betaDeg: number, gammaDeg: number): Mat3 {
  const a = alphaDeg * D2R, b = betaDeg * D2R, g = gammaDeg * D2R;
  const ca = Math.cos(a), sa = Math.sin(a), cb = Math.cos(b), sb = Math.sin(b), cg = Math.cos(g), sg = Math.sin(g);
  return [
    ca * cb, ca * sb * sg - sa * cg, ca * sb * cg + sa * sg,
    sa * cb, sa * sb * sg + ca * cg, sa * sb * cg - ca * sg,
    -sb, cb * sg, cb * cg,
  ];
}

/** Z-Y-X angles [deg] of a rotation matrix (beta in [-90, 90]; at the singularity gamma = 0). */
export function eulerZYXFromRotation(R: Mat3): Vec3 {
  const sb = Math.max(-1, Math.min(1, -R[6]));
  const beta = Math.asin(sb);
  let alpha: number, gamma: number;
  if (Math.abs(sb) < 1 - 1e-12) {
    alpha = Math.atan2(R[3], R[0]);
    gamma = Math.atan2(R[7], R[8]);
  } else {
    gamma = 0;
    alpha = Math.atan2(-R[1], R[4]);
  }
  return [alpha / D2R, beta / D2R, gamma / D2R];
}

export function quatFromRotation(R: Mat3): Quat {
  const [m00, m01, m02, m10, m11, m12, m20, m21, m22] = R;
  const tr = m00 + m11 + m22;
  let x: number, y: number, z: number, w: number;
  if (tr > 0) {
    const s = 0.5 / Math.sqrt(tr + 1);
    w = 0.25 / s; x = (m21 - m12) * s; y = (m02 - m20) * s; z = (m10 - m01) * s;
  } else if (m00 > m11 && m00 > m22) {
    const s = 2 * Math.sqrt(1 + m00 - m11 - m22);
    w = (m21 - m12) / s; x = 0.25 * s; y = (m01 + m10) / s; z = (m02 + m20) / s;
  } else if (m11 > m22) {
    const s = 2 * Math.sqrt(1 + m11 - m00 - m22);
    w = (m02 - m20) / s; x = (m01 + m10) / s; y = 0.25 * s; z = (m12 + m21) / s;
  } else {
    const s = 2 * Math.sqrt(1 + m22 - m00 - m11);
    w = (m10 - m01) / s; x = (m02 + m20) / s; y = (m12 + m21) / s; z = 0.25 * s;
  }
  return [x, y, z, w];
}

export function rotationFromQuat(x: number, y: number, z: number, w: number): Mat3 {
  const n = Math.hypot(x, y, z, w) || 1;
  x /= n; y /= n; z /= n; w /= n;
  return [
    1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w),
    2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w),
    2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y),
  ];
}

export function mulMatVec(R: Mat3, v: ArrayLike<number>): Vec3 {
  return [
    R[0] * v[0] + R[1] * v[1] + R[2] * v[2],
    R[3] * v[0] + R[4] * v[1] + R[5] * v[2],
    R[6] * v[0] + R[7] * v[1] + R[8] * v[2],
  ];
}

export function cross(a: ArrayLike<number>, b: ArrayLike<number>): Vec3 {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}

export interface CableDoc { anchor_m: number[]; attachment_m: number[]; name?: string | null }
export interface BoxDoc { center_m: number[]; half_extents_m: number[] }
export interface EnvelopeSide { max: number[][]; min: number[][] }
export interface SafetyDoc {
  rider_point_m?: number[];
  envelope?: Record<string, EnvelopeSide>;
  onset_max_g_s?: number;
  msdv_max_m_s15?: number;
  body_box?: BoxDoc;
  clearance_m?: number;
  floor_z_m?: number | null;
  ceiling_z_m?: number | null;
}
export interface LimitsDoc {
  length_min_m?: number | null;
  length_max_m?: number | null;
  cable_speed_max_m_s?: number | null;
  cable_accel_max_m_s2?: number | null;
  cable_jerk_max_m_s3?: number | null;
  tension_min_N?: number | null;
  tension_max_N?: number | null;
  tension_rate_max_N_s?: number | null;
}
export interface RigDoc {
  format?: string;
  name: string;
  id?: string;
  builtin?: boolean;
  cables: CableDoc[];
  mass_kg?: number;
  gravity_m_s2?: number;
  limits?: LimitsDoc;
  home_pose?: number[];
  safety?: SafetyDoc;
  [k: string]: unknown;
}

/** The rig's fixed geometry in the form the views use. */
export class RigModel {
  readonly n: number;
  readonly anchors: Vec3[];
  readonly attachments: Vec3[];
  readonly floorZ: number;
  readonly ceilingZ: number;
  readonly box: BoxDoc;
  readonly riderPoint: Vec3;
  readonly gravity: number;
  readonly limits: Required<{ [K in keyof LimitsDoc]: number | null }>;
  readonly homePose: number[];

  constructor(readonly doc: RigDoc) {
    this.n = doc.cables.length;
    this.anchors = doc.cables.map((c) => [c.anchor_m[0], c.anchor_m[1], c.anchor_m[2]]);
    this.attachments = doc.cables.map((c) => [c.attachment_m[0], c.attachment_m[1], c.attachment_m[2]]);
    const zs = this.anchors.map((a) => a[2]);
    const s = doc.safety ?? {};
    this.floorZ = s.floor_z_m ?? Math.min(...zs);
    this.ceilingZ = s.ceiling_z_m ?? Math.max(...zs);
    this.box = s.body_box ?? { center_m: [0, 0, 0.2], half_extents_m: [0.2, 0.2, 0.2] };
    const rp = s.rider_point_m ?? [0, 0, 0.35];
    this.riderPoint = [rp[0], rp[1], rp[2]];
    this.gravity = doc.gravity_m_s2 ?? 9.81;
    const l = doc.limits ?? {};
    this.limits = {
      length_min_m: l.length_min_m ?? null, length_max_m: l.length_max_m ?? null,
      cable_speed_max_m_s: l.cable_speed_max_m_s ?? null, cable_accel_max_m_s2: l.cable_accel_max_m_s2 ?? null,
      cable_jerk_max_m_s3: l.cable_jerk_max_m_s3 ?? null, tension_min_N: l.tension_min_N ?? null,
      tension_max_N: l.tension_max_N ?? null, tension_rate_max_N_s: l.tension_rate_max_N_s ?? null,
    };
    this.homePose = doc.home_pose ?? [0, 0, 1.5, 0, 0, 0];
  }

  /** Attachment points in {B} for a position p and rotation R (n × 3). */
  attachmentsWorld(p: ArrayLike<number>, R: Mat3): Vec3[] {
    return this.attachments.map((a) => {
      const r = mulMatVec(R, a);
      return [p[0] + r[0], p[1] + r[1], p[2] + r[2]];
    });
  }

  /** Cable lengths (inverse kinematics, eqs. 1–2) of a pose [x, y, z, α, β, γ] (m, deg). */
  lengths(pose: ArrayLike<number>): number[] {
    const R = rotationFromEulerZYX(pose[3], pose[4], pose[5]);
    return this.attachmentsWorld([pose[0], pose[1], pose[2]], R).map((q, i) => {
      const a = this.anchors[i];
      return Math.hypot(a[0] - q[0], a[1] - q[1], a[2] - q[2]);
    });
  }

  /** The horizontal bounding box of the anchors (x0, x1, y0, y1). */
  footprint(): [number, number, number, number] {
    const xs = this.anchors.map((a) => a[0]), ys = this.anchors.map((a) => a[1]);
    return [Math.min(...xs), Math.max(...xs), Math.min(...ys), Math.max(...ys)];
  }
}

/** Limits in force: the rig's, overridden by the ride's non-null entries. */
export function effectiveLimits(rig: LimitsDoc | undefined, ride: LimitsDoc | undefined): LimitsDoc {
  const out: LimitsDoc = { ...(rig ?? {}) };
  for (const [k, v] of Object.entries(ride ?? {})) if (v !== null && v !== undefined) (out as Record<string, unknown>)[k] = v;
  return out;
}
