// Ride files as text: YAML (the repo's sample format) or JSON, both ways.

import yaml from "js-yaml";
import type { RideDoc } from "./ride";

export type TextFormat = "yaml" | "json";

export function dumpRide(doc: RideDoc, format: TextFormat): string {
  if (format === "json") return JSON.stringify(doc, null, 2) + "\n";
  // flow style from depth 3 on: the pose and amplitude lists inline, as the sample rides write them
  return yaml.dump(doc, { noRefs: true, lineWidth: 120, flowLevel: 3, sortKeys: false });
}

export class TextError extends Error {
  constructor(message: string, readonly line: number | null = null) { super(message); }
}

/** Parse YAML or JSON (JSON is YAML, but its own parser gives better messages). */
export function parseRide(text: string, format?: TextFormat): RideDoc {
  const fmt = format ?? (/^\s*[{[]/.test(text) ? "json" : "yaml");
  let v: unknown;
  try {
    v = fmt === "json" ? JSON.parse(text) : yaml.load(text, { schema: yaml.JSON_SCHEMA });
  } catch (e) {
    const err = e as { message: string; mark?: { line: number } };
    throw new TextError(err.message.split("\n")[0], err.mark ? err.mark.line + 1 : null);
  }
  if (!v || typeof v !== "object" || Array.isArray(v)) throw new TextError("a ride file is a mapping (format, name, keyframes, …)");
  return v as RideDoc;
}

export function guessFormat(filename: string): TextFormat {
  return /\.json$/i.test(filename) ? "json" : "yaml";
}
