import { gapThresholdS } from '../recording/frame-clock.ts';
import { median } from '../recording/timing.ts';

/** Samples of one three-axis sensor on its own time base (any time unit, strictly increasing). */
export interface TimedVec3 {
  time: Float64Array;
  x: Float64Array;
  y: Float64Array;
  z: Float64Array;
}

export interface MergeOptions {
  /** Factor applied to the accelerometer values (unit conversion and sign, e.g. −9.80665). */
  accScale: number;
  /** Factor applied to the gyro values (e.g. 180/π for rad/s → deg/s). */
  gyroScale: number;
  /**
   * Longest gyro interval that may be bridged by interpolation, in the time unit of the inputs.
   * Default: the timing model's bridge limit, max(0.25 s, 3 periods) of the gyro (docs/timing.md):
   * late and dropped frames are bridged, a gap is not.
   */
  maxBridge?: number;
  /** Input time unit → seconds (1e-9 for nanoseconds), for the default bridge limit. */
  timeToS?: number;
}

export interface MergeResult {
  /** The accelerometer's own timestamps that were kept (input time unit). */
  time: Float64Array;
  acc: [Float64Array, Float64Array, Float64Array];
  gyro: [Float64Array, Float64Array, Float64Array];
  /** Accelerometer samples dropped because they lie before the first / after the last gyro sample. */
  droppedBefore: number;
  droppedAfter: number;
  /** Accelerometer samples dropped because the gyro has a gap around them (never bridged). */
  droppedInGyroGaps: number;
  maxBridge: number;
  /** True when some kept accelerometer time is not a gyro time: the gyro was resampled. */
  interpolated: boolean;
}

/**
 * Merge an accelerometer and a gyroscope that have their own time bases onto ONE time base: the
 * accelerometer's timestamps. The gyro is linearly interpolated between its two samples that
 * bracket each accelerometer time, g(t) = g_j + (t − t_j)/(t_{j+1} − t_j) · (g_{j+1} − g_j).
 * There is no extrapolation: accelerometer samples outside the gyro's time span are dropped, and
 * so are those whose bracketing gyro interval is longer than `maxBridge` (a gap, e.g. a pause).
 * Accelerometer values are only scaled, never resampled, so their statistics are untouched;
 * linear interpolation low-passes the gyro slightly when the gyro rate is close to the
 * accelerometer rate (and not at all when it is much higher or the timestamps coincide).
 */
export function mergeOntoAccTimes(acc: TimedVec3, gyro: TimedVec3, opts: MergeOptions): MergeResult {
  const ta = acc.time;
  const tg = gyro.time;
  const na = ta.length;
  const ng = tg.length;
  const maxBridge = opts.maxBridge ?? bridgeLimit(tg, opts.timeToS ?? 1);
  const out = {
    time: new Float64Array(na),
    acc: [new Float64Array(na), new Float64Array(na), new Float64Array(na)] as MergeResult['acc'],
    gyro: [new Float64Array(na), new Float64Array(na), new Float64Array(na)] as MergeResult['gyro'],
  };
  const [ax, ay, az] = out.acc;
  const [gx, gy, gz] = out.gyro;
  let before = 0;
  let after = 0;
  let inGaps = 0;
  let interpolated = false;
  let k = 0;
  let j = 0;
  const first = ng ? tg[0] : Infinity;
  const last = ng ? tg[ng - 1] : -Infinity;
  for (let i = 0; i < na; i++) {
    const t = ta[i];
    if (t < first) {
      before++;
      continue;
    }
    if (t > last) {
      after++;
      continue;
    }
    while (j < ng - 2 && tg[j + 1] <= t) j++;
    const j1 = ng > 1 ? j + 1 : j;
    const dt = tg[j1] - tg[j];
    if (dt > maxBridge) {
      inGaps++;
      continue;
    }
    const w = dt > 0 ? (t - tg[j]) / dt : 0;
    if (w !== 0 && w !== 1) interpolated = true;
    const w0 = 1 - w;
    out.time[k] = t;
    ax[k] = acc.x[i] * opts.accScale;
    ay[k] = acc.y[i] * opts.accScale;
    az[k] = acc.z[i] * opts.accScale;
    gx[k] = (w0 * gyro.x[j] + w * gyro.x[j1]) * opts.gyroScale;
    gy[k] = (w0 * gyro.y[j] + w * gyro.y[j1]) * opts.gyroScale;
    gz[k] = (w0 * gyro.z[j] + w * gyro.z[j1]) * opts.gyroScale;
    k++;
  }
  const cut = (a: Float64Array) => a.slice(0, k);
  return {
    time: cut(out.time),
    acc: out.acc.map(cut) as MergeResult['acc'],
    gyro: out.gyro.map(cut) as MergeResult['gyro'],
    droppedBefore: before,
    droppedAfter: after,
    droppedInGyroGaps: inGaps,
    maxBridge,
    interpolated,
  };
}

/** The bridge limit in the input's time unit: gapThresholdS of the median interval. */
function bridgeLimit(time: Float64Array, timeToS: number): number {
  return gapThresholdS(medianInterval(time) * timeToS) / timeToS;
}

/** Median of the first differences (NaN for fewer than two samples). */
export function medianInterval(time: Float64Array): number {
  if (time.length < 2) return NaN;
  const n = Math.min(time.length - 1, 100_000); // a long record: the first 100k intervals suffice
  const dt = new Float64Array(n);
  for (let i = 0; i < n; i++) dt[i] = time[i + 1] - time[i];
  return median(dt);
}
