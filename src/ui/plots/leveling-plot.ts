import type { Envelope } from '../../core/recording/decimate.ts';
import { h } from '../dom.ts';
import { tLeveling } from '../i18n/messages/leveling.ts';
import { baseConfig, baseLayout, loadPlotly } from './plotly.ts';
import { movedNotes, movedShapes, onTimePick, spanRects, type StillnessOverlay } from './stillness-plot.ts';

export type { StillnessOverlay } from './stillness-plot.ts';

const AXIS_COLORS = ['#d62728', '#2ca02c', '#1f77b4'];
const SPAN_FILL = 'rgba(255, 176, 0, 0.18)';

export interface PositionSpan {
  label: string;
  startS: number;
  endS: number;
}

/** The plot's words in the UI language (legend names f_x, f_y, f_z and position labels are symbols). */
export interface LevelingPlotText {
  title: string;
  timeAxis: string;
  forceAxis: string;
}

/** The plot's words in the current UI language (messages/leveling.ts). */
export function levelingPlotText(): LevelingPlotText {
  return { title: tLeveling('plotTitle'), timeAxis: tLeveling('plotTime'), forceAxis: tLeveling('plotForce') };
}

/**
 * Experiment 3's figure (the paper's Fig. 8): the accelerometer's three axes over the whole
 * session (min/max-decimated envelope, m/s²) with the averaged position spans shaded and named.
 * Returns the plot element (for plotToPng).
 */
export async function plotLevelingAcc(
  el: HTMLElement,
  env: Envelope,
  spans: readonly PositionSpan[],
  text: LevelingPlotText = levelingPlotText(),
  overlay?: StillnessOverlay,
): Promise<HTMLElement> {
  const Plotly = await loadPlotly();
  const div = h('div', { class: 'plot', testid: 'level-plot-acc' });
  el.append(div);
  const traces = ['x', 'y', 'z'].map((n, k) => ({
    type: 'scatter' as const,
    mode: 'lines' as const,
    x: Array.from(env.timeS),
    y: Array.from(env.values[k]),
    name: `f_${n}`,
    line: { width: 1.4, color: AXIS_COLORS[k] },
  }));
  const shapes = spanRects(spans, SPAN_FILL, { width: 0 });
  const moved = movedShapes(overlay);
  const movedLabels = movedNotes(overlay);
  const annotations = spans.map((s) => ({
    x: (s.startS + s.endS) / 2,
    y: 1,
    xref: 'x' as const,
    yref: 'paper' as const,
    yanchor: 'bottom' as const,
    text: s.label,
    showarrow: false,
    font: { size: 12, color: '#0a0a0a' },
  }));
  const layout = {
    ...baseLayout,
    height: 360,
    margin: { ...baseLayout.margin, t: 48, b: 84 },
    title: { text: text.title, font: { size: 14 }, y: 0.98 },
    legend: { orientation: 'h' as const, x: 1, xanchor: 'right' as const, y: -0.32 },
    xaxis: { title: { text: text.timeAxis } },
    yaxis: { title: { text: text.forceAxis }, automargin: true },
    shapes: [...shapes, ...moved],
    annotations: [...annotations, ...movedLabels],
    ...(overlay?.onPick ? { dragmode: 'zoom' as const } : {}),
  };
  if (overlay?.onPick) layout.yaxis = { ...layout.yaxis, fixedrange: true } as typeof layout.yaxis;
  await Plotly.newPlot(div, traces as never, layout as never, baseConfig as never);
  if (overlay?.onPick) onTimePick(div, overlay.onPick);
  div.dataset.moving = String(overlay?.moving.length ?? 0);
  return div;
}
