import type { Envelope } from '../../core/recording/decimate.ts';
import { h } from '../dom.ts';
import { baseConfig, baseLayout, loadPlotly } from './plotly.ts';

const AXIS_COLORS = ['#d62728', '#2ca02c', '#1f77b4'];
const MOVED_FILL = 'rgba(214, 39, 40, 0.28)';
const PICKED_FILL = 'rgba(31, 119, 180, 0.14)';
const HEIGHT = 280;

/** Where the phone moved (stillness/detect.ts) and what to do when the student drags a span. */
export interface StillnessOverlay {
  moving: readonly { startS: number; endS: number }[];
  movedLabel: string;
  /** Called with the dragged time span (a zoom along the time axis; the other axis is fixed). */
  onPick?: (fromS: number, toS: number) => void;
}

/** Time spans as rectangles over the plot's height, below the traces (Plotly layout shapes). */
export function spanRects(spans: readonly { startS: number; endS: number }[], fillcolor: string, line: { width: number; color?: string }) {
  return spans.map((s) => ({
    type: 'rect' as const,
    xref: 'x' as const,
    yref: 'paper' as const,
    x0: s.startS,
    x1: s.endS,
    y0: 0,
    y1: 1,
    fillcolor,
    line,
    layer: 'below' as const,
  }));
}

/** The moving spans as red rectangles over the plot's height. */
export function movedShapes(overlay: StillnessOverlay | undefined) {
  return spanRects(overlay?.moving ?? [], MOVED_FILL, { width: 1, color: '#a50f15' });
}

/** "moved" written at the foot of each moving span (Plotly annotations). */
export function movedNotes(overlay: StillnessOverlay | undefined) {
  return (overlay?.moving ?? []).map((s) => ({
    x: (s.startS + s.endS) / 2,
    y: 0.02,
    xref: 'x' as const,
    yref: 'paper' as const,
    yanchor: 'bottom' as const,
    text: overlay!.movedLabel,
    showarrow: false,
    font: { size: 12, color: '#67000d' },
  }));
}

/** Calls `pick` with the time span the student zoomed to by dragging along the time axis. */
export function onTimePick(div: HTMLElement, pick: (fromS: number, toS: number) => void): void {
  const gd = div as unknown as { on(ev: string, f: (e: Record<string, unknown> | undefined) => void): void };
  gd.on('plotly_relayout', (e) => {
    const a = Number(e?.['xaxis.range[0]']);
    const b = Number(e?.['xaxis.range[1]']);
    if (Number.isFinite(a) && Number.isFinite(b) && b > a) pick(a, b);
  });
}

/** The compact plot's words, translated by the caller. */
export interface SessionMotionText {
  title: string;
  timeAxis: string;
  rateAxis: string;
}

export interface SessionMotionPlot {
  el: HTMLElement;
  /** Shades the chosen span (null: none, the whole recording). */
  mark(fromS: number | null, toS: number | null): Promise<void>;
}

/**
 * A compact plot of a session for picking a still span: the gyro's three axes (°/s, the
 * min/max envelope; rates show motion best) with the moving spans shaded red and the chosen span
 * blue. Dragging along the time axis picks a span (`overlay.onPick`).
 */
export async function plotSessionMotion(
  el: HTMLElement,
  env: Envelope,
  text: SessionMotionText,
  overlay: StillnessOverlay,
  testid: string,
): Promise<SessionMotionPlot> {
  const Plotly = await loadPlotly();
  const div = h('div', { class: 'plot', testid, style: `min-height: ${HEIGHT}px` });
  el.append(div);
  const traces = ['x', 'y', 'z'].map((n, k) => ({
    type: 'scatter' as const,
    mode: 'lines' as const,
    x: Array.from(env.timeS),
    y: Array.from(env.values[3 + k] ?? []),
    name: `ω_${n}`,
    line: { width: 1.2, color: AXIS_COLORS[k] },
  }));
  const moved = movedShapes(overlay);
  const layout = {
    ...baseLayout,
    height: HEIGHT,
    margin: { ...baseLayout.margin, t: 36, b: 96 },
    title: { text: text.title, font: { size: 14 }, y: 0.97 },
    legend: { orientation: 'h' as const, x: 1, xanchor: 'right' as const, y: -0.42, yanchor: 'top' as const },
    xaxis: { title: { text: text.timeAxis, standoff: 4 } },
    yaxis: { title: { text: text.rateAxis }, automargin: true, fixedrange: true },
    shapes: moved,
    annotations: movedNotes(overlay),
    dragmode: 'zoom' as const,
  };
  await Plotly.newPlot(div, traces as never, layout as never, baseConfig as never);
  if (overlay.onPick) onTimePick(div, overlay.onPick);
  div.dataset.moving = String(overlay.moving.length);
  return {
    el: div,
    async mark(fromS, toS) {
      const t0 = env.timeS.length ? env.timeS[0] : 0;
      const t1 = env.timeS.length ? env.timeS[env.timeS.length - 1] : 0;
      const picked = fromS === null && toS === null ? [] : spanRects([{ startS: fromS ?? t0, endS: toS ?? t1 }], PICKED_FILL, { width: 2, color: '#08519c' });
      div.dataset.picked = picked.length ? `${fromS ?? ''}–${toS ?? ''}` : '';
      await Plotly.relayout(div, { shapes: [...moved, ...picked] } as never);
    },
  };
}
