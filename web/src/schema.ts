// Inline validation from the service's own ride schema (GET /v1/schemas/ride, JSON Schema 2020-12
// as pydantic writes it). Only the keywords that schema uses are implemented; errors carry the
// service's location syntax (`keyframes[3].pose`), so client and server errors land on the same
// table cell.

export interface JsonSchema {
  $ref?: string;
  $defs?: Record<string, JsonSchema>;
  type?: string | string[];
  const?: unknown;
  enum?: unknown[];
  properties?: Record<string, JsonSchema>;
  required?: string[];
  additionalProperties?: boolean | JsonSchema;
  items?: JsonSchema;
  minItems?: number;
  maxItems?: number;
  minLength?: number;
  maxLength?: number;
  minimum?: number;
  maximum?: number;
  exclusiveMinimum?: number;
  exclusiveMaximum?: number;
  anyOf?: JsonSchema[];
  oneOf?: JsonSchema[];
  default?: unknown;
  description?: string;
  title?: string;
  [k: string]: unknown;
}

export interface FieldError { loc: string; msg: string }

const typeOf = (v: unknown): string => {
  if (v === null) return "null";
  if (Array.isArray(v)) return "array";
  if (typeof v === "number") return Number.isInteger(v) ? "integer" : "number";
  return typeof v;
};

function typeMatches(v: unknown, t: string): boolean {
  const k = typeOf(v);
  if (t === "number") return k === "number" || k === "integer";
  return k === t;
}

const join = (base: string, key: string | number) =>
  typeof key === "number" ? `${base}[${key}]` : base ? `${base}.${key}` : key;

export class Validator {
  constructor(readonly root: JsonSchema) {}

  private resolve(s: JsonSchema): JsonSchema {
    let guard = 0;
    while (s.$ref && guard++ < 20) {
      const name = s.$ref.replace(/^#\/\$defs\//, "");
      const d = this.root.$defs?.[name];
      if (!d) break;
      s = { ...d, ...Object.fromEntries(Object.entries(s).filter(([k]) => k !== "$ref")) };
    }
    return s;
  }

  /** The schema of a path like `keyframes[0].hold` (the Keyframe branch for pose items). */
  schemaAt(path: (string | number)[], value?: unknown): JsonSchema | undefined {
    let s: JsonSchema | undefined = this.root;
    let v: unknown = value;
    for (const key of path) {
      if (!s) return undefined;
      s = this.resolve(s);
      if (s.oneOf || s.anyOf) s = this.pick(s.oneOf ?? s.anyOf!, v);
      if (!s) return undefined;
      s = this.resolve(s);
      if (typeof key === "number") s = s.items;
      else s = s.properties?.[key];
      v = v && typeof v === "object" ? (v as Record<string | number, unknown>)[key] : undefined;
    }
    if (s) s = this.resolve(s);
    return s;
  }

  private pick(branches: JsonSchema[], v: unknown): JsonSchema | undefined {
    let best: JsonSchema | undefined;
    let bestN = Infinity;
    for (const b of branches) {
      const n = this.errors(v, b, "").length;
      if (n === 0) return b;
      // an object branch whose `const` discriminator matches wins over the others
      const r = this.resolve(b);
      const disc = r.properties && Object.entries(r.properties).find(([, p]) => "const" in this.resolve(p));
      const bonus = disc && v && typeof v === "object" && (v as Record<string, unknown>)[disc[0]] === this.resolve(disc[1]).const ? -1000 : 0;
      if (n + bonus < bestN) { best = b; bestN = n + bonus; }
    }
    return best;
  }

  validate(v: unknown): FieldError[] {
    return this.errors(v, this.root, "");
  }

  errors(v: unknown, schema: JsonSchema, loc: string): FieldError[] {
    const s = this.resolve(schema);
    const out: FieldError[] = [];
    const err = (msg: string, at = loc) => out.push({ loc: at, msg });
    if (s.anyOf || s.oneOf) {
      const branches = (s.anyOf ?? s.oneOf)!;
      const ok = branches.filter((b) => this.errors(v, b, loc).length === 0).length;
      if (ok === 0) return this.errors(v, this.pick(branches, v) ?? branches[0], loc);
      if (s.oneOf && ok > 1) err("matches more than one variant");
    }
    if (s.const !== undefined && v !== s.const) err(`must be ${JSON.stringify(s.const)}`);
    if (s.enum && !s.enum.some((e) => e === v)) err(`must be one of ${s.enum.map((e) => JSON.stringify(e)).join(", ")}`);
    if (s.type) {
      const types = Array.isArray(s.type) ? s.type : [s.type];
      if (!types.some((t) => typeMatches(v, t))) {
        err(`must be ${types.map((t) => (t === "array" ? "a list" : t === "object" ? "an object" : t === "integer" ? "an integer" : `a ${t}`)).join(" or ")}`);
        return out;
      }
    }
    if (typeof v === "number") {
      if (!Number.isFinite(v)) err("must be a finite number");
      if (s.minimum !== undefined && v < s.minimum) err(`must be ≥ ${s.minimum}`);
      if (s.maximum !== undefined && v > s.maximum) err(`must be ≤ ${s.maximum}`);
      if (s.exclusiveMinimum !== undefined && v <= s.exclusiveMinimum) err(`must be > ${s.exclusiveMinimum}`);
      if (s.exclusiveMaximum !== undefined && v >= s.exclusiveMaximum) err(`must be < ${s.exclusiveMaximum}`);
    }
    if (typeof v === "string") {
      if (s.minLength !== undefined && v.length < s.minLength) err(s.minLength === 1 ? "must not be empty" : `at least ${s.minLength} characters`);
      if (s.maxLength !== undefined && v.length > s.maxLength) err(`at most ${s.maxLength} characters`);
    }
    if (Array.isArray(v)) {
      if (s.minItems !== undefined && v.length < s.minItems) err(`needs at least ${s.minItems} items, has ${v.length}`);
      if (s.maxItems !== undefined && v.length > s.maxItems) err(`takes at most ${s.maxItems} items, has ${v.length}`);
      if (s.items) v.forEach((x, i) => out.push(...this.errors(x, s.items!, join(loc, i))));
    }
    if (v && typeof v === "object" && !Array.isArray(v)) {
      const o = v as Record<string, unknown>;
      for (const r of s.required ?? []) if (!(r in o) || o[r] === undefined) err("is required", join(loc, r));
      for (const [k, x] of Object.entries(o)) {
        if (x === undefined) continue;
        const ps = s.properties?.[k];
        if (ps) out.push(...this.errors(x, ps, join(loc, k)));
        else if (s.additionalProperties === false) err("is not a known field", join(loc, k));
        else if (s.additionalProperties && typeof s.additionalProperties === "object") out.push(...this.errors(x, s.additionalProperties, join(loc, k)));
      }
    }
    return out;
  }
}
