import { useEffect, useState } from "preact/hooks";

type T = { id: number; text: string };
let items: T[] = [];
let next = 1;
const subs = new Set<() => void>();

/** A short message in the corner (busy service, saved, copied …). */
export function toast(text: string, ms = 3500): void {
  const id = next++;
  items = [...items, { id, text }];
  subs.forEach((f) => f());
  setTimeout(() => { items = items.filter((t) => t.id !== id); subs.forEach((f) => f()); }, ms);
}

export function Toasts() {
  const [, setV] = useState(0);
  useEffect(() => { const f = () => setV((v) => v + 1); subs.add(f); return () => { subs.delete(f); }; }, []);
  return <div class="toasts" aria-live="polite">{items.map((t) => <div class="toast" key={t.id}>{t.text}</div>)}</div>;
}
