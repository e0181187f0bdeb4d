// Undo/redo of every edit: snapshots of the (small) ride document. Edits that continue one
// gesture (typing in one cell, dragging the gizmo or a timeline marker) share a `coalesce` key
// and become one step.

export class History<T> {
  private past: { state: T; key: string | null; at: number }[] = [];
  private future: T[] = [];
  private lastKey: string | null = null;
  private lastAt = 0;

  constructor(private limit = 500, private coalesceMs = 1500) {}

  /** Record `before` as the state to return to, unless this edit continues the previous one. */
  push(before: T, key: string | null = null, now = Date.now()): void {
    const continues = key !== null && key === this.lastKey && now - this.lastAt < this.coalesceMs;
    if (!continues) {
      this.past.push({ state: before, key, at: now });
      if (this.past.length > this.limit) this.past.shift();
    }
    this.future = [];
    this.lastKey = key;
    this.lastAt = now;
  }

  /** Break coalescing (e.g. at the end of a drag). */
  seal(): void {
    this.lastKey = null;
  }

  undo(current: T): T | null {
    const e = this.past.pop();
    if (!e) return null;
    this.future.push(current);
    this.lastKey = null;
    return e.state;
  }

  redo(current: T): T | null {
    const s = this.future.pop();
    if (s === undefined) return null;
    this.past.push({ state: current, key: null, at: 0 });
    this.lastKey = null;
    return s;
  }

  get canUndo(): boolean { return this.past.length > 0; }
  get canRedo(): boolean { return this.future.length > 0; }

  clear(): void {
    this.past = [];
    this.future = [];
    this.lastKey = null;
  }
}
