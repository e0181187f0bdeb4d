import { useEffect, useState } from "preact/hooks";
import type { Emitter } from "../store";

/** Re-render when the emitter emits. */
export function useEmitter(e: Emitter | null | undefined): number {
  const [, setV] = useState(0);
  useEffect(() => {
    if (!e) return;
    return e.subscribe(() => setV((v) => v + 1));
  }, [e]);
  return e?.version ?? 0;
}

export function download(name: string, text: string, type = "application/octet-stream"): void {
  const url = URL.createObjectURL(new Blob([text], { type }));
  const a = document.createElement("a");
  a.href = url;
  a.download = name;
  document.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

/** Ask for a file; resolves with its name and text. */
export function pickFile(accept: string): Promise<{ name: string; text: string } | null> {
  return new Promise((resolve) => {
    const input = document.createElement("input");
    input.type = "file";
    input.accept = accept;
    input.style.display = "none";
    input.onchange = async () => {
      const f = input.files?.[0];
      input.remove();
      resolve(f ? { name: f.name, text: await f.text() } : null);
    };
    document.body.appendChild(input);
    input.click();
  });
}
