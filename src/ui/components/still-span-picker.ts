import type { AppContext } from '../context.ts';
import { fmt, h, replaceChildren } from '../dom.ts';
import { sayFailure } from '../i18n/core-text.ts';
import { tComponents as t } from '../i18n/messages/components.ts';
import { plotSessionMotion, type SessionMotionPlot, type StillnessOverlay } from '../plots/stillness-plot.ts';
import type { StillnessView } from '../../worker/api-leveling.ts';

const PLOT_BUCKETS = 600;

export interface StillSpanPickerOptions {
  /** Test ids: `<prefix>-use-longest`, `<prefix>-span-whole`, `<prefix>-span-plot`, `<prefix>-motion-plot`. */
  prefix: string;
  /** The screen's own From/To fields (seconds of the session; empty = that end of the recording). */
  from: HTMLInputElement;
  to: HTMLInputElement;
  /** After a button or a drag on the plot filled the fields (the screen re-runs or re-proposes). */
  onPick(): void;
}

/**
 * The still-span picker (docs/stillness.md) of the leveling, drift and Allan screens: around a
 * screen's From/To fields, a "Use the longest still span (a–b s)" button when the phone moved,
 * "Whole recording" when a span is given, and a drag along a plot's time axis that fills the
 * fields. A screen with its own plot passes `overlay()` to it; the others `load()` the compact
 * gyro plot of the session (one worker call that also finds where the phone moved).
 */
export interface StillSpanPicker {
  /** The two buttons (a row). */
  buttons: HTMLElement;
  /** Where `load()` draws the compact plot (data-state loading | ready | error). */
  plotBox: HTMLElement;
  /** Fills From/To (null = empty) and calls onPick. */
  set(fromS: number | null, toS: number | null): void;
  /** Where the phone moved in the session (shown by the buttons and the overlay). */
  show(st: StillnessView | null): void;
  /** The last stillness shown. */
  stillness(): StillnessView | null;
  /** Moving spans and the drag handler for a screen's own plot. */
  overlay(): StillnessOverlay;
  /** Reads the session in the worker, draws the compact plot, shows its stillness. */
  load(ctx: AppContext, sessionId: string): Promise<StillnessView | null>;
}

/** 0.1 s steps inwards, so a still span stays inside the still part. */
const up1 = (x: number) => Math.ceil(x * 10) / 10;
const down1 = (x: number) => Math.floor(x * 10) / 10;
const round1 = (x: number) => Math.round(x * 10) / 10;

export function stillSpanPicker(o: StillSpanPickerOptions): StillSpanPicker {
  const buttons = h('div', { class: 'row', testid: `${o.prefix}-span-buttons` });
  const plotBox = h('div', { testid: `${o.prefix}-span-plot` });
  let current: StillnessView | null = null;
  let plot: SessionMotionPlot | null = null;
  let seq = 0;

  const field = (i: HTMLInputElement): number | null => {
    const v = i.value.trim() === '' ? null : Number(i.value.trim().replace(',', '.'));
    return v === null || Number.isFinite(v) ? v : null;
  };
  const refresh = () => {
    const longest = current?.longestStill;
    const useLongest = longest && current!.moving.length
      ? h('button', { class: 'primary', testid: `${o.prefix}-use-longest`, onclick: () => set(up1(longest.startS), down1(longest.endS)) },
        t('spanLongest', { from: fmt(up1(longest.startS), 1), to: fmt(down1(longest.endS), 1) }))
      : null;
    const whole = o.from.value.trim() || o.to.value.trim()
      ? h('button', { testid: `${o.prefix}-span-whole`, onclick: () => set(null, null) }, t('spanWhole'))
      : null;
    replaceChildren(buttons, useLongest, whole);
    buttons.hidden = !useLongest && !whole;
    void plot?.mark(field(o.from), field(o.to));
  };
  const set = (a: number | null, b: number | null) => {
    o.from.value = a === null ? '' : String(a);
    o.to.value = b === null ? '' : String(b);
    refresh();
    o.onPick();
  };
  for (const i of [o.from, o.to]) {
    i.addEventListener('input', refresh);
    i.addEventListener('change', refresh);
  }
  const overlay = (): StillnessOverlay => ({
    moving: current?.moving ?? [],
    movedLabel: t('plotMoved'),
    onPick: (a, b) => set(round1(a), round1(b)),
  });
  const show = (st: StillnessView | null) => {
    current = st;
    refresh();
  };
  refresh();

  return {
    buttons,
    plotBox,
    set,
    show,
    stillness: () => current,
    overlay,
    async load(ctx, sessionId) {
      const mine = ++seq;
      plot = null;
      show(null);
      plotBox.dataset.state = 'loading';
      replaceChildren(plotBox, h('p', { class: 'muted' }, t('motionPlotLoading')));
      const res = await ctx.worker.sessionStillness(sessionId, PLOT_BUCKETS);
      if (mine !== seq) return null;
      if (!res.ok) {
        plotBox.dataset.state = 'error';
        replaceChildren(plotBox, h('div', { class: 'notice error' }, sayFailure(res)));
        return null;
      }
      const st = res.value.stillness;
      show(st);
      const holder = h('div');
      replaceChildren(plotBox, holder); // in the page before Plotly measures its width
      const drawn = await plotSessionMotion(holder, res.value.envelope,
        { title: t('motionPlotTitle'), timeAxis: t('motionPlotTime'), rateAxis: t('motionPlotRate') }, overlay(), `${o.prefix}-motion-plot`);
      if (mine !== seq) return null;
      plotBox.append(
        h('p', { class: 'muted', testid: `${o.prefix}-motion-summary` }, st.moving.length
          ? t('motionPlotMoved', { n: st.moving.length, pct: fmt(st.stillFraction * 100, 0) })
          : t('motionPlotStill')));
      plot = drawn;
      plotBox.dataset.state = 'ready';
      plotBox.dataset.moving = String(st.moving.length);
      refresh();
      return st;
    },
  };
}
