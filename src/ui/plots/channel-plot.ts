import type { Envelope } from '../../core/recording/decimate.ts';
import { h } from '../dom.ts';
import { baseConfig, baseLayout, loadPlotly } from './plotly.ts';

const AXIS_COLORS = ['#d62728', '#2ca02c', '#1f77b4'];

/** The plots' words, translated by the caller (plots never pick a language themselves). */
export interface ChannelPlotLabels {
  accTitle: string;
  gyroTitle: string;
  timeAxis: string;
  /** Legend suffix of the compensated traces (envelopes with 12 channels). */
  compensated?: string;
}

/**
 * A session's six channels as two plots (accelerometer m/s², gyro °/s), each readable on its own
 * on a phone. On zoom the caller's `refine` supplies a new envelope for the visible range
 * (re-downsampling on zoom, docs/platform.md). Titles and the axis title come from `labels`.
 */
export async function plotChannels(
  el: HTMLElement,
  env: Envelope,
  labels: ChannelPlotLabels,
  refine?: (fromS: number, toS: number) => Promise<Envelope | null>,
): Promise<HTMLElement[]> {
  const Plotly = await loadPlotly();
  const panels = [
    { title: labels.accTitle, names: ['x', 'y', 'z'], offset: 0, testid: 'plot-acc' },
    { title: labels.gyroTitle, names: ['x', 'y', 'z'], offset: 3, testid: 'plot-gyro' },
  ];
  const divs: HTMLElement[] = [];
  for (const p of panels) {
    const div = h('div', { class: 'plot', testid: p.testid });
    el.append(div);
    divs.push(div);
    // 12 channels = raw then compensated (dashed, same colour per axis)
    const traces = (e: Envelope) =>
      (e.values.length >= 12 ? [0, 6] : [0]).flatMap((shift) =>
        p.names.map((n, k) => ({
          type: 'scatter' as const,
          mode: 'lines' as const,
          x: Array.from(e.timeS),
          y: Array.from(e.values[shift + p.offset + k]),
          name: shift ? `${n} ${labels.compensated ?? '(compensated)'}` : n,
          line: { width: 1.4, color: AXIS_COLORS[k], dash: shift ? ('dash' as const) : ('solid' as const) },
        })));
    const layout = {
      ...baseLayout,
      height: 300,
      title: { text: p.title, font: { size: 14 } },
      legend: { orientation: 'h' as const, x: 1, xanchor: 'right' as const, y: 1.12 },
      // Tick labels as drawn, within baseLayout's fixed 56 px left margin (room for '−0.0005'):
      // automargin and the overflow check measure every label's box (forced layouts) and may
      // draw the plot twice, a third of newPlot's time on a throttled phone (issue 18, CPU profile)
      xaxis: { title: { text: labels.timeAxis }, ticklabeloverflow: 'allow' as const },
      yaxis: { ticklabeloverflow: 'allow' as const },
    };
    const startMs = performance.now();
    await Plotly.newPlot(div, traces(env) as never, layout as never, baseConfig as never);
    performance.measure(`newPlot ${p.testid}`, { start: startMs }); // user timing, read by the bench (app-open.ts)
    if (!refine) continue;
    const gd = div as unknown as { on(ev: string, fn: (e: Record<string, unknown>) => void): void };
    gd.on('plotly_relayout', async (ev) => {
      if (!('xaxis.range[0]' in ev) && !('xaxis.autorange' in ev)) return;
      const next = await refine((ev['xaxis.range[0]'] as number) ?? NaN, (ev['xaxis.range[1]'] as number) ?? NaN);
      if (!next) return;
      const t = traces(next);
      await Plotly.restyle(div, { x: t.map((d) => d.x), y: t.map((d) => d.y) } as never);
    });
  }
  return divs;
}
