import type { Envelope } from '../../core/recording/decimate.ts';
import { h } from '../dom.ts';
import { baseConfig, baseLayout, loadPlotly } from './plotly.ts';

const AXIS_COLORS = ['#d62728', '#2ca02c', '#1f77b4'];
const AXIS_NAMES = ['x', 'y', 'z'];

/** The figure's height: two subplots of ~220 px each on a phone, as tall as each of the two plots it replaced. */
export const CHANNEL_PLOT_HEIGHT_PX = 560;
/** One 14 px title line (the accelerometer's at the top, the gyro's between the subplots). */
const TITLE_PX = 22;
/** One row of the horizontal legend at baseLayout's 13 px font (Plotly: the line sample, the gap, the text). */
const LEGEND_ROW_PX = 22;
/** Between the two subplots: the gyro title. */
const GAP_PX = 28;
const MARGIN = { l: 56, r: 12, b: 44 };

/** The plots' words, translated by the caller (plots never pick a language themselves). */
export interface ChannelPlotLabels {
  accTitle: string;
  gyroTitle: string;
  timeAxis: string;
  /** Legend suffix of the compensated traces (envelopes with 12 channels). */
  compensated?: string;
}

/**
 * Rows a horizontal legend of these names takes in `widthPx` (Plotly's legend entry: 40 px of
 * line sample and gaps, then the text, ~7.5 px a character at 13 px; legend/draw.js
 * computeLegendDimensions wraps entries at the plot's width). An estimate: the margins are
 * fixed (no automargin relayout), so the top margin is sized from it, with a character's slack.
 */
export function legendRows(names: string[], widthPx: number): number {
  let rows = 1;
  let usedPx = 0;
  for (const n of names) {
    const entryPx = 40 + 7.5 * (n.length + 1);
    if (usedPx > 0 && usedPx + entryPx > widthPx) {
      rows++;
      usedPx = 0;
    }
    usedPx += entryPx;
  }
  return rows;
}

/**
 * The figure's layout: both sensors as two stacked subplots of ONE Plotly figure (issue 18: each
 * `newPlot` pays Plotly's fixed cost — defaults, framework, axes, legend text measuring — so one
 * figure pays it once), sharing the time axis (a zoom in either moves both), each with its own y
 * axis and title; one legend (x, y, z: the same colour per axis in both sensors, a tap hides that
 * axis in both). Fixed margins (`autoexpand: false`): Plotly's automargin measured the legend and
 * drew the figure's margin pushers twice; axis types given, so Plotly does not scan the data to
 * guess them (autoType).
 */
export function channelLayout(labels: ChannelPlotLabels, legendNames: string[], widthPx: number) {
  const topPx = TITLE_PX + legendRows(legendNames, widthPx - MARGIN.l - MARGIN.r) * LEGEND_ROW_PX;
  const areaPx = CHANNEL_PLOT_HEIGHT_PX - topPx - MARGIN.b;
  const gyroTop = (areaPx - GAP_PX) / 2 / areaPx;
  const accBottom = 1 - gyroTop;
  const title = (text: string) => ({ text, font: { size: 14 } });
  return {
    ...baseLayout,
    height: CHANNEL_PLOT_HEIGHT_PX,
    margin: { ...MARGIN, t: topPx, autoexpand: false },
    // at the top of the figure; the legend below it, above the accelerometer's subplot
    title: { ...title(labels.accTitle), x: 0.5, xanchor: 'center' as const, yref: 'container' as const, y: 1, yanchor: 'top' as const, pad: { t: 4 } },
    legend: { orientation: 'h' as const, x: 1, xanchor: 'right' as const, y: 1, yanchor: 'bottom' as const },
    annotations: [{
      ...title(labels.gyroTitle), showarrow: false, xref: 'paper' as const, yref: 'paper' as const,
      x: 0.5, xanchor: 'center' as const, y: gyroTop, yanchor: 'bottom' as const, yshift: 4,
    }],
    // Tick labels as drawn, within the fixed 56 px left margin (room for '−0.0005'): automargin and
    // the overflow check measure every label's box (forced layouts, issue 18 CPU profile)
    xaxis: { type: 'linear' as const, anchor: 'y2', title: { text: labels.timeAxis }, ticklabeloverflow: 'allow' as const },
    yaxis: { type: 'linear' as const, anchor: 'x', domain: [accBottom, 1], ticklabeloverflow: 'allow' as const },
    yaxis2: { type: 'linear' as const, anchor: 'x', domain: [0, gyroTop], ticklabeloverflow: 'allow' as const },
  };
}

/** The traces: per sensor x, y, z (and with 12 channels the compensated ones, dashed, same colour per axis). */
export function channelTraces(e: Envelope, labels: ChannelPlotLabels) {
  const shifts = e.values.length >= 12 ? [0, 6] : [0];
  return [{ offset: 0, yaxis: 'y' }, { offset: 3, yaxis: 'y2' }].flatMap((p) =>
    shifts.flatMap((shift) =>
      AXIS_NAMES.map((n, k) => ({
        type: 'scatter' as const,
        mode: 'lines' as const,
        // typed arrays as they are (Plotly reads them; no copy into Arrays, none through plotSafe's walk)
        x: e.timeS,
        y: e.values[shift + p.offset + k],
        xaxis: 'x',
        yaxis: p.yaxis,
        name: shift ? `${n} ${labels.compensated ?? '(compensated)'}` : n,
        legendgroup: `${n}${shift}`,
        showlegend: p.offset === 0,
        line: { width: 1.4, color: AXIS_COLORS[k], dash: shift ? ('dash' as const) : ('solid' as const) },
      }))));
}

/**
 * A session's six channels as one figure of two subplots (accelerometer m/s², gyro °/s), each
 * readable on its own on a phone. On zoom the caller's `refine` supplies a new envelope for the
 * visible range (re-downsampling on zoom, docs/platform.md). Titles and the axis title come from
 * `labels`. Returns the figure's element (test id `plot-channels`).
 */
export async function plotChannels(
  el: HTMLElement,
  env: Envelope,
  labels: ChannelPlotLabels,
  refine?: (fromS: number, toS: number) => Promise<Envelope | null>,
): Promise<HTMLElement> {
  const Plotly = await loadPlotly();
  const div = h('div', { class: 'plot', testid: 'plot-channels', style: `min-height: ${CHANNEL_PLOT_HEIGHT_PX}px` });
  el.append(div);
  const traces = channelTraces(env, labels);
  const layout = channelLayout(labels, traces.filter((d) => d.showlegend).map((d) => d.name), div.clientWidth || 360);
  const startMs = performance.now();
  await Plotly.newPlot(div, traces as never, layout as never, baseConfig as never);
  performance.measure('newPlot plot-channels', { start: startMs }); // user timing, read by the bench (app-open.ts)
  if (!refine) return div;
  const gd = div as unknown as { on(ev: string, fn: (e: Record<string, unknown>) => void): void };
  gd.on('plotly_relayout', async (ev) => {
    if (!('xaxis.range[0]' in ev) && !('xaxis.autorange' in ev)) return;
    const next = await refine((ev['xaxis.range[0]'] as number) ?? NaN, (ev['xaxis.range[1]'] as number) ?? NaN);
    if (!next) return;
    const t = channelTraces(next, labels);
    await Plotly.restyle(div, { x: t.map((d) => d.x), y: t.map((d) => d.y) } as never);
  });
  return div;
}

/**
 * Draws a small figure of the session plot's shape off screen, once, and removes it: Plotly's
 * first `newPlot` in a page compiles and warms most of its drawing code, ~0.3 of the ~0.4 s a
 * session's plot took at 4× CPU throttle (issue 18 row 1b). Run by the sessions list's idle
 * prefetch, so that a tap on a row pays for drawing its own data only.
 */
export async function warmChannelPlot(): Promise<void> {
  const Plotly = await loadPlotly();
  const div = h('div', { 'aria-hidden': 'true', style: 'position: fixed; left: -10000px; top: 0; width: 360px; visibility: hidden' });
  document.body.append(div);
  try {
    const n = 32;
    const env: Envelope = { timeS: Float64Array.from({ length: n }, (_, i) => i), values: Array.from({ length: 6 }, (_, c) => Float64Array.from({ length: n }, (_, i) => Math.sin(i + c))) };
    const labels: ChannelPlotLabels = { accTitle: '·', gyroTitle: '·', timeAxis: '·' };
    const traces = channelTraces(env, labels);
    await Plotly.newPlot(div, traces as never, channelLayout(labels, traces.filter((d) => d.showlegend).map((d) => d.name), 360) as never, baseConfig as never);
    Plotly.purge(div);
  } finally {
    div.remove();
  }
}
