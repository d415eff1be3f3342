import type { CoreText } from '../text.ts';
import { ALLAN_TEXTS as T } from './texts.ts';
import { DataError } from '../errors.ts';
import { indexRange, type Column, type Gap, type Recording } from '../recording/recording.ts';
import { analyzeTiming, assignSlots, detectTimestampGaps, mergeGaps, type TimingStats } from '../recording/timing.ts';
import { recordDurationS } from '../recording/duration.ts';

/** The gap-free stretch of a recording an Allan analysis uses, and why. */
export interface SpanChoice {
  /** Sample indices [start, end). */
  start: number;
  end: number;
  reason: CoreText;
  /** All gaps of the record (known + detected from timestamps). */
  gaps: Gap[];
  /** How long the span lasts, s: last − first + its mean interval (recording/duration.ts). */
  durationS: number;
}

/**
 * Gap-free spans of `rec` (gaps from events merged with the timing model's gaps: intervals over
 * max(0.25 s, 3 periods), docs/timing.md; late frames are not gaps), within [fromS, toS] when
 * given; picks the longest. Gaps are never bridged.
 */
export function chooseSpan(rec: Recording, fromS?: number, toS?: number): SpanChoice {
  return chooseSpanOf(rec.timeS, rec.gaps, fromS, toS);
}

/**
 * What analyzeAllan works out from the timestamps alone before it looks at a sample, for a
 * recording on one timeline: the span (chooseSpan) and the timing of its stamps (analyzeTiming).
 * The app's worker makes it with the span proposal and hands it to the job (AllanOptions.prepared).
 */
export interface PreparedSpan {
  fromS?: number;
  toS?: number;
  span: SpanChoice;
  timing: TimingStats;
}

export function prepareSpan(rec: Recording, fromS?: number, toS?: number, span = chooseSpan(rec, fromS, toS)): PreparedSpan {
  return { fromS, toS, span, timing: analyzeTiming(rec.timeS, span.start, span.end) };
}

/** chooseSpan for any stream: its timestamps and the gaps known from events. */
export function chooseSpanOf(t: Float64Array, knownGaps: Gap[], fromS?: number, toS?: number): SpanChoice {
  const gaps = mergeGaps(knownGaps, detectTimestampGaps(t));
  const requested = fromS !== undefined || toS !== undefined;
  const [a, b] = indexRange(t, fromS ?? -Infinity, toS ?? Infinity);
  if (b - a < 1) {
    throw new DataError({ text: T('noSamplesBetween', { from: fromS ?? T('theStart'), to: toS ?? T('theEnd') }), field: 'from/to' });
  }
  const segments: [number, number][] = [];
  let s = a;
  for (const g of gaps) {
    if (g.endS <= t[s] || g.startS >= t[b - 1]) continue;
    let e = s;
    while (e < b && t[e] <= g.startS) e++;
    if (e > s) segments.push([s, e]);
    s = e;
    while (s < b && t[s] < g.endS) s++; // samples inside a known gap are not used
  }
  if (s < b) segments.push([s, b]);
  const dur = ([i, j]: [number, number]) => t[j - 1] - t[i];
  let best = segments[0] ?? [a, a];
  for (const seg of segments) if (dur(seg) > dur(best)) best = seg;
  const range = { from: t[a].toFixed(2), to: t[b - 1].toFixed(2) };
  const split = { spans: segments.length, gaps: segments.length - 1 };
  const reason =
    segments.length <= 1
      ? requested ? T('spanRequestedNoGaps', range) : T('spanNoGaps')
      : requested ? T('spanRequestedLongest', { ...range, ...split }) : T('spanLongest', split);
  return { start: best[0], end: best[1], reason, gaps, durationS: recordDurationS(best[1] - best[0], t[best[0]], t[best[1] - 1]) };
}

export interface UniformSeries {
  tau0S: number;
  /** The six channels on a uniform grid (views of the input when used as-is). */
  columns: Column[];
  /**
   * as-is: one sample per clock slot, nothing missing; on-grid: samples put in their clock
   * slots, short holes bridged; resampled: no fixed-rate clock, linearly interpolated.
   */
  timing: 'as-is' | 'on-grid' | 'resampled';
  jitterS: number;
  /** Late or dropped frames bridged, doubled frames, and their share of the slots. */
  missedFrames: number;
  doubledFrames: number;
  bridgedFraction: number;
  note: CoreText;
}

/**
 * Stamps are on no fixed-rate clock when they scatter by more than this fraction of the period
 * about their slots (nearest-slot residuals of random times are uniform in ±½: SD 0.29), or when
 * more than this share of the slots is missed or doubled.
 */
export const IRREGULAR_SCATTER = 0.25;

/**
 * Puts a gap-free span on a uniform time grid by the timing model (recording/frame-clock.ts,
 * docs/timing.md): each sample goes into its clock slot (dispatch jitter is a property of the
 * stamps, not of the values, so the values are not interpolated); a slot left empty by a late or
 * dropped frame is filled by linear interpolation between its neighbours; of two samples in one
 * slot the later is kept. For white noise this changes σ_A by ≈ 0.75·p at τ ≥ 2τ0 (p = the share
 * of bridged, doubled and late slots; derivation in docs/timing.md; measured ≤ p at 2 %). Samples
 * whose stamps scatter by more than IRREGULAR_SCATTER periods about any clock are linearly
 * interpolated onto a uniform grid instead (a low-pass at the shortest τ, said in the note).
 */
export function uniformSeries(timeS: Float64Array, columns: Column[], known?: TimingStats): UniformSeries {
  const count = timeS.length;
  if (count < 2) throw new DataError({ text: T('spanTooFewSamples'), field: 'time_s' });
  // `known`: analyzeTiming of these very timestamps, when the caller has it (AllanOptions.prepared)
  const timing = known ?? analyzeTiming(timeS, 0, count);
  const T0 = timing.periodS;
  const c = timing.counts;
  const pct = ((100 * timing.jitterS) / T0).toFixed(2);
  const rate = (1 / T0).toFixed(3);
  const base = { tau0S: T0, jitterS: timing.jitterS, missedFrames: c.missedFrames, doubledFrames: c.doubledFrames };
  const slotsSpanned = timing.slotsSpanned;
  if (timing.jitterS > IRREGULAR_SCATTER * T0 || c.missedFrames + c.doubledFrames > IRREGULAR_SCATTER * slotsSpanned) {
    return { ...base, columns: resampleLinear(timeS, columns, T0), timing: 'resampled', bridgedFraction: 0, note: T('timingResampled', { pct, rate }) };
  }
  if (c.missedFrames === 0 && c.doubledFrames === 0 && c.lateSamples === 0) {
    return { ...base, columns, timing: 'as-is', bridgedFraction: 0, note: T('timingAsIs', { pct, rate }) };
  }
  const n = slotsSpanned;
  // a late sample carries the value of its dispatch time, a held one: it counts as bridged too
  const bridgedFraction = (c.missedFrames + c.doubledFrames + c.lateSamples) / n;
  const consecutive = n === count; // nothing missed or doubled: the columns are already the grid
  let out = columns;
  if (!consecutive) {
    // the slots only now: a clean record (as-is, above) never needs them
    const slots = new Float64Array(count);
    assignSlots(timeS, 0, count, timing.clockPeriodS, slots);
    out = columns.map((col) => fillSlots(col, slots, n));
  }
  const note = T('timingOnGrid', {
    pct,
    rate,
    missed: c.missedFrames,
    fraction: (100 * (c.missedFrames / n)).toFixed(2),
    holes: c.bridgedHoles,
    longest: ((c.longestHoleFrames + 1) * T0).toFixed(3),
    doubled: c.doubledFrames,
    late: c.lateSamples,
    bound: Math.max(0.1, 100 * bridgedFraction).toPrecision(2),
  });
  return { ...base, columns: out, timing: 'on-grid', bridgedFraction, note };
}

/**
 * One column onto its slots: values in their slots, empty slots linearly interpolated between
 * their neighbours. (A fill shrunk towards the local mean, f = μ + (√6 − 2)(ȳ − μ), keeps the
 * white-noise variance of the cluster means at large τ but was measured no better over all τ on
 * the simulated browser, 2 % late: docs/timing.md. Plain interpolation is the standard.)
 */
function fillSlots(col: Column, slots: Float64Array, n: number): Float64Array {
  const out = new Float64Array(n);
  let prevSlot = -1;
  let prev = 0;
  for (let i = 0; i < slots.length; i++) {
    const s = slots[i];
    const v = col[i];
    const hole = s - prevSlot;
    if (prevSlot >= 0 && hole > 1) {
      for (let k = 1; k < hole; k++) out[prevSlot + k] = prev + ((v - prev) * k) / hole;
    }
    out[s] = v; // a doubled slot keeps the later sample
    prevSlot = s;
    prev = v;
  }
  return out;
}

/** Linear interpolation onto t0 + k·dt (only for stamps that follow no fixed-rate clock). */
function resampleLinear(timeS: Float64Array, columns: Column[], dtS: number): Float64Array[] {
  const n = Math.floor((timeS[timeS.length - 1] - timeS[0]) / dtS + 1e-9) + 1;
  const out = columns.map(() => new Float64Array(n));
  let j = 0;
  for (let k = 0; k < n; k++) {
    const tk = timeS[0] + k * dtS;
    while (j < timeS.length - 2 && timeS[j + 1] < tk) j++;
    const f = Math.min(1, Math.max(0, (tk - timeS[j]) / (timeS[j + 1] - timeS[j])));
    for (let c = 0; c < columns.length; c++) out[c][k] = columns[c][j] + f * (columns[c][j + 1] - columns[c][j]);
  }
  return out;
}
