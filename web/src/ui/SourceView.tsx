import { useEffect, useRef, useState } from "preact/hooks";
import { canonical, shapeError } from "../ride";
import { dumpRide, parseRide, TextError, type TextFormat } from "../rideText";
import type { EditorStore } from "../store";

/**
 * The ride as YAML or JSON, round-tripping with the table: typing here updates the document
 * (one undo step per pause) as soon as the text parses; edits elsewhere rewrite the text unless
 * it is being edited.
 */
export function SourceView({ store }: { store: EditorStore }) {
  const [format, setFormat] = useState<TextFormat>("yaml");
  const [text, setText] = useState(() => dumpRide(store.doc, "yaml"));
  const [err, setErr] = useState<{ msg: string; line: number | null } | null>(null);
  const mine = useRef<string>(canonical(store.doc)); // the document the text stands for
  const focused = useRef(false);

  useEffect(() => {
    const c = canonical(store.doc);
    if (c !== mine.current && !focused.current) {
      mine.current = c;
      setText(dumpRide(store.doc, format));
      setErr(null);
    }
  });

  const switchTo = (f: TextFormat) => {
    setFormat(f);
    mine.current = canonical(store.doc);
    setText(dumpRide(store.doc, f));
    setErr(null);
  };

  const onInput = (v: string) => {
    setText(v);
    try {
      const doc = parseRide(v, format);
      const shape = shapeError(doc);
      if (shape) { setErr({ msg: shape, line: null }); return; }
      setErr(null);
      mine.current = canonical(doc);
      store.replaceDoc(doc, "source");
    } catch (e) {
      setErr({ msg: (e as Error).message, line: e instanceof TextError ? e.line : null });
    }
  };

  const errs = store.clientErrors;
  return (
    <div style={{ display: "flex", flexDirection: "column", flex: 1, minHeight: 0 }}>
      <div class="row" style={{ marginBottom: "6px" }}>
        <span class="muted">Format</span>
        <button class={`small ${format === "yaml" ? "primary" : ""}`} onClick={() => switchTo("yaml")}>YAML</button>
        <button class={`small ${format === "json" ? "primary" : ""}`} onClick={() => switchTo("json")}>JSON</button>
        <span class="spacer" />
        <span class="muted">edits apply as soon as the text parses</span>
      </div>
      <textarea class={`source ${err ? "invalid" : ""}`} aria-label="Ride source" spellcheck={false} value={text}
                onFocus={() => { focused.current = true; }} onBlur={() => { focused.current = false; store.history.seal(); }}
                onInput={(e) => onInput((e.target as HTMLTextAreaElement).value)} />
      {err && <div class="bad" role="alert">{err.line ? `line ${err.line}: ` : ""}{err.msg}</div>}
      {!err && errs.length > 0 && <div class="bad" role="alert">{errs.slice(0, 5).map((e) => <div key={e.loc + e.msg}>{e.loc}: {e.msg}</div>)}</div>}
    </div>
  );
}
