import type { Column } from './recording.ts';
import { selectKth } from './select.ts';

/**
 * Quantization step detection from first differences (docs/platform.md: Chrome rounds acceleration
 * to 0.1 m/s² and rotation rate to 0.1 °/s). A channel is quantized with step q when (almost)
 * every value is an integer multiple of q; q is found as the smallest non-zero first difference
 * that is common, then checked against all values.
 */
export interface QuantizationResult {
  /** The detected step in the channel's unit, or null when the values are not on a grid. */
  step: number | null;
  /** Share of values that lie on the grid k·step (1 for a perfectly quantized channel). */
  onGridFraction: number;
  /** Number of distinct values seen (a handful means the noise does not dither the step). */
  distinctValues: number;
}

const MAX_SCAN = 200_000; // enough samples to see the grid; keeps an 8-hour record cheap
const GRID_TOLERANCE = 1e-3; // |v/q − round(v/q)|: float32 storage of 0.1·k (k < 2000) is within 1e-4

export function detectQuantization(values: Column): QuantizationResult {
  const n = Math.min(values.length, MAX_SCAN);
  if (n < 3) return { step: null, onGridFraction: 0, distinctValues: n };
  const diffs = new Float64Array(n);
  let nd = 0;
  const distinct = new Set<number>();
  for (let i = 0; i < n; i++) {
    if (distinct.size <= 1000) distinct.add(values[i]);
    if (i > 0) {
      const d = Math.abs(values[i] - values[i - 1]);
      if (d > 0) diffs[nd++] = d;
    }
  }
  if (nd === 0) return { step: null, onGridFraction: 1, distinctValues: distinct.size };
  // The smallest difference that occurs at least 1% as often as differences do at all
  // (its 1 % quantile, by quickselect: a sort of 200 000 differences cost ~130 ms).
  const minCount = Math.max(1, Math.floor(nd * 0.01));
  const raw = selectKth(diffs.subarray(0, nd), Math.min(nd - 1, minCount - 1));
  // Float32 storage blurs the step (9.8 − 9.7 = 0.0999994 in float32): prefer the shortest
  // decimal near the raw difference on which the values lie.
  let best = { step: raw, fraction: 0 };
  for (const candidate of [1, 2, 3, 6].map((p) => Number(raw.toPrecision(p)))) {
    if (!(candidate > 0) || Math.abs(candidate - raw) > 0.05 * raw) continue;
    const fraction = onGridFraction(values, n, candidate);
    if (fraction > best.fraction) best = { step: candidate, fraction };
    if (fraction > 0.99) break;
  }
  return {
    step: best.fraction > 0.99 ? best.step : null,
    onGridFraction: best.fraction,
    distinctValues: distinct.size,
  };
}

function onGridFraction(values: Column, n: number, q: number): number {
  let onGrid = 0;
  for (let i = 0; i < n; i++) {
    const r = values[i] / q;
    if (Math.abs(r - Math.round(r)) < GRID_TOLERANCE) onGrid++;
  }
  return onGrid / n;
}
