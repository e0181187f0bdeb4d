import { useEffect, useRef, useState } from "preact/hooks";
import type { TimelineItem, TimelineSegment } from "../ride";
import type { EditorStore, Playback } from "../store";

const COLORS: Record<string, string> = {
  authored: "var(--authored)", planned: "var(--planned)", ptp: "var(--ptp)", hold: "var(--hold)", motion: "var(--motion)",
};
const LABELS: Record<string, string> = { authored: "authored", planned: "planned (jerk-limited)", ptp: "PTP", hold: "hold", motion: "canned motion" };

export interface TimelineData { items: TimelineItem[]; segments: TimelineSegment[]; duration: number; planned: boolean }

const H = 78, PAD_L = 8, PAD_R = 8, SEG_Y = 36, SEG_H = 12, MK_Y = 22;

function ticks(duration: number): number[] {
  const target = duration / 10;
  const steps = [0.1, 0.2, 0.5, 1, 2, 5, 10, 15, 30, 60, 120, 300];
  const step = steps.find((s) => s >= target) ?? 600;
  const out: number[] = [];
  for (let t = 0; t <= duration + 1e-9; t += step) out.push(Math.round(t * 1000) / 1000);
  return out;
}

/**
 * Keyframes as markers on ride time (after a compile at their planned times), holds as bars,
 * segments coloured by authored / planned / PTP. Click a marker to select it; drag a timed one
 * to retime it (snaps to 0.01 s; one undo step per drag); click elsewhere to move the playhead.
 */
export function Timeline({ store, playback, data, hasTrack }: { store: EditorStore; playback: Playback; data: TimelineData; hasTrack: boolean }) {
  const ref = useRef<SVGSVGElement>(null);
  const head = useRef<SVGLineElement>(null);
  const [width, setWidth] = useState(800);
  const [drag, setDrag] = useState<{ index: number; t: number } | null>(null);
  const duration = Math.max(data.duration, playback.duration, 1) * 1.02;
  const x = (t: number) => PAD_L + (t / duration) * (width - PAD_L - PAD_R);
  const tOf = (px: number) => Math.max(0, ((px - PAD_L) / (width - PAD_L - PAD_R)) * duration);

  useEffect(() => {
    const el = ref.current!;
    const ro = new ResizeObserver(() => setWidth(el.clientWidth || 800));
    ro.observe(el);
    return () => ro.disconnect();
  }, []);
  useEffect(() => playback.onTick((t) => {
    if (playback.playing && playback.frames % 4 !== 1) return; // its turn among the page's moving parts (Editor)
    const h = head.current;
    if (h) { const px = x(t); h.setAttribute("x1", String(px)); h.setAttribute("x2", String(px)); }
  }), [playback, width, duration]);

  const local = (e: PointerEvent) => {
    const r = ref.current!.getBoundingClientRect();
    return e.clientX - r.left;
  };
  const down = (e: PointerEvent, it: TimelineItem) => {
    e.stopPropagation();
    store.select(it.index);
    if (!it.timed) return;
    (e.currentTarget as Element).setPointerCapture(e.pointerId);
    setDrag({ index: it.index, t: it.time });
  };
  const moveDrag = (e: PointerEvent) => {
    if (!drag) return;
    const t = Math.round(tOf(local(e)) * 100) / 100;
    setDrag({ ...drag, t });
    store.edit((d) => { const k = d.keyframes[drag.index] as { t?: number }; k.t = t; }, `timeline:${drag.index}`);
  };
  const up = () => { if (drag) { setDrag(null); store.history.seal(); } };

  const sel = store.selected;
  const px = x(playback.time);
  return (
    <div class="timeline">
      <svg ref={ref} height={H} role="img" aria-label="Timeline" data-planned={String(data.planned)}
           onPointerDown={(e) => { if (hasTrack) playback.seek(tOf(local(e as unknown as PointerEvent))); }}
           onPointerMove={(e) => moveDrag(e as unknown as PointerEvent)} onPointerUp={up} onPointerCancel={up}>
        {ticks(duration).map((t) => (
          <g key={t}>
            <line x1={x(t)} x2={x(t)} y1={SEG_Y + SEG_H + 2} y2={SEG_Y + SEG_H + 7} stroke="#9aa4b2" />
            <text x={x(t)} y={H - 6} font-size="10" text-anchor="middle" fill="#5d6878">{t}s</text>
          </g>
        ))}
        <line x1={PAD_L} x2={width - PAD_R} y1={SEG_Y + SEG_H / 2} y2={SEG_Y + SEG_H / 2} stroke="#e1e5ea" stroke-width="2" />
        {data.segments.map((s, j) => (
          <rect key={`s${j}`} class={`seg seg-${s.cls}`} x={x(s.start)} y={s.cls === "hold" ? SEG_Y + 2 : SEG_Y} width={Math.max(1.5, x(s.end) - x(s.start))} height={s.cls === "hold" ? SEG_H - 4 : SEG_H}
                rx="2" fill={COLORS[s.cls]} opacity={data.planned ? 0.9 : 0.45}>
            <title>{`${LABELS[s.cls]}${s.segment !== null ? ` · segment ${s.segment}` : ""} · keyframes ${s.keyframes.join(", ")} · ${s.start.toFixed(2)}–${s.end.toFixed(2)} s`}</title>
          </rect>
        ))}
        {data.items.map((it) => {
          const t = drag && drag.index === it.index ? drag.t : it.time;
          const cx = x(t);
          const r = sel === it.index ? 7 : 5;
          return (
            <g key={`k${it.index}`} class={`marker ${it.timed ? "timed" : ""}`} data-index={it.index} data-time={t.toFixed(3)}
               onPointerDown={(e) => down(e as unknown as PointerEvent, it)}>
              <rect x={cx - 8} y={MK_Y - 10} width="16" height="20" fill="transparent" />
              <path d={`M ${cx} ${MK_Y - r} L ${cx + r} ${MK_Y} L ${cx} ${MK_Y + r} L ${cx - r} ${MK_Y} Z`}
                    fill={it.estimated ? "#fff" : sel === it.index ? "#e08a00" : "#1f6feb"} stroke={sel === it.index ? "#b35900" : "#1f6feb"} stroke-width="1.5"
                    stroke-dasharray={it.estimated ? "2 2" : undefined} />
              <text x={cx} y={MK_Y - 10} font-size="9" text-anchor="middle" fill="#5d6878">{it.index}</text>
              <title>{`keyframe ${it.index} at ${t.toFixed(2)} s${it.timed ? " (authored t: drag to retime)" : it.estimated ? " (estimated: compile for the planned time)" : " (planned)"}`}</title>
            </g>
          );
        })}
        <line ref={head} x1={px} x2={px} y1={4} y2={SEG_Y + SEG_H + 4} stroke="#d9342b" stroke-width="1.5" visibility={hasTrack ? "visible" : "hidden"} />
      </svg>
      <div class="row muted" style={{ fontSize: "11px" }}>
        {Object.keys(LABELS).map((k) => <span key={k}><span class="swatch" style={{ background: COLORS[k] }} />{LABELS[k]}</span>)}
        <span class="spacer" />
        <span>{data.planned ? "planned times of the compiled track" : "estimated times (compile for the planned ones)"}</span>
      </div>
    </div>
  );
}
