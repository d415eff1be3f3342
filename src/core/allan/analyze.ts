import type { CoreText } from '../text.ts';
import { ALLAN_TEXTS as T } from './texts.ts';
import { compensateColumns, compensateRecording } from '../calibration/compensate.ts';
import type { CalibrationProfile } from '../calibration/profile.ts';
import { DataError } from '../errors.ts';
import { quantizationStepOf } from '../recording/quantization.ts';
import { channelColumns, type Column, type Recording, type Vec3Columns } from '../recording/recording.ts';
import { allanDeviation } from './allan-deviation.ts';
import { allanConfidence, type ConfidenceMethod } from './confidence.ts';
import { identifyNoise, type Coefficients, type ValleyReading } from './noise-id.ts';
import type { RateUnit } from './noise-terms.ts';
import { recordLengthForFloor, type FloorRecordLength } from './record-length.ts';
import { chooseSpan, chooseSpanOf, uniformSeries, type PreparedSpan, type UniformSeries } from './span.ts';
import { tauGrid, type AllanEstimator, type TauSpec } from './tau-grid.ts';
import { allanMotionNotes } from '../stillness/checks.ts';
import type { StillnessReport } from '../stillness/detect.ts';
import { allanScratch } from './wasm-kernel.ts';

import { AllanCancelled, AXIS_NAMES, type AxisName } from './merge.ts';

export { AllanCancelled, AXIS_NAMES, mergeAllanResults, type AxisName } from './merge.ts';

export interface AllanOptions {
  taus?: TauSpec;
  estimator?: AllanEstimator;
  fromS?: number;
  toS?: number;
  calibration?: CalibrationProfile;
  /**
   * Only these axes (default all six). Lets callers spread one analysis over several threads:
   * each computes its axes, `mergeAllanResults` joins them (the shared parts are identical).
   */
  axes?: readonly AxisName[];
  /**
   * Leave out the notes about the whole record (stillness, issue 14): for the second and later
   * parts of a split analysis, whose record notes `mergeAllanResults` drops (it keeps the first
   * part's). Saves a full pass over the six channels per extra thread.
   */
  recordNotes?: boolean;
  /**
   * detectStillness(rec) when the caller has it already (the app's worker keeps one per session,
   * worker/stillness-memo.ts): the record notes read it instead of scanning the six channels again.
   */
  stillness?: StillnessReport;
  /**
   * prepareSpan(rec, fromS, toS) when the caller has it (the app's worker makes it with the span
   * proposal): the span and its timing are not worked out again. Used only when its from/to are
   * these options' and the recording is on one timeline (own-clock streams have a span each).
   */
  prepared?: PreparedSpan;
}

/** Chrome-style rounding of the samples to a step q, and what it means for the curve. */
export interface RoundingInfo {
  step: number;
  /** White noise the rounding alone adds when dithered: q·√(τ0/12) (variance q²/12 per sample). */
  white_noise_equivalent: number;
  /** Quantization coefficient if the step is an angle/velocity step per sample: q·τ0/√12. */
  quantization_equivalent: number;
  /** True when the measured white noise is within 20 % of what the rounding alone gives. */
  dominates_white_noise: boolean;
}

/** One axis, shaped like the CLI JSON (snake_case: it is the JSON contract). */
export interface AllanAxis {
  unit: RateUnit;
  taus_s: number[];
  m: number[];
  adev: number[];
  adev_low: number[];
  adev_high: number[];
  clusters: number[];
  edf: (number | null)[];
  alpha: (number | null)[];
  ci_method: ConfidenceMethod[];
  reliable: boolean[];
  coefficients: Coefficients;
  /** The paper's reading rule: σ_min / 0.664 at the valley bottom (noise-id.ts), null without a valley (always set by analyzeAllan; optional for hand-made axes). */
  valley_reading?: ValleyReading | null;
  /**
   * Where there is no valley, the paper's "needs a longer record" with the record length the curve
   * suggests (record-length.ts: at least / recommended, s); null when there is a valley.
   */
  valley_missing?: { text: CoreText; minimum_s: number | null; recommended_s: number | null } | null;
  fit: Coefficients;
  rounding: RoundingInfo | null;
  record_length_for_floor: FloorRecordLength | null;
  notes: CoreText[];
}

export interface AllanResult {
  sample_rate_hz: number;
  duration_s: number;
  estimator: AllanEstimator;
  taus: TauSpec;
  span: {
    start_s: number;
    end_s: number;
    duration_s: number;
    samples: number;
    reason: CoreText;
    timing: 'as-is' | 'on-grid' | 'resampled';
    /** Late or dropped frames bridged and doubled frames in the span (docs/timing.md). */
    missed_frames: number;
    doubled_frames: number;
    jitter_ms: number;
    gaps_in_record: number;
  };
  /** Each sensor's own clock, when the recording keeps them apart (imports; `Recording.native`). */
  clocks?: Partial<Record<'acc' | 'gyro', AllanClock>>;
  calibration: string | null;
  axes: Record<AxisName, AllanAxis>;
  notes: CoreText[];
}

/**
 * The Allan variance test of a recording: a gap-free span (the longest, or the longest inside
 * options.fromS/toS), put on its clock's uniform grid (span.ts: as-is, or each sample in its slot
 * with late frames bridged),
 * optionally compensated with a calibration profile, then for each of the six axes the Allan
 * deviation, its confidence limits, reliability flags and the IEEE 952 noise coefficients.
 * Plain structured-clone-safe result; throws DataError for unusable input.
 */
export function analyzeAllan(
  rec: Recording,
  options: AllanOptions = {},
  onProgress?: (fraction: number) => void,
  isCancelled?: () => boolean,
): AllanResult {
  const estimator = options.estimator ?? 'overlapping';
  const taus = options.taus ?? 'octave';
  const prepared = options.prepared && !rec.native && options.prepared.fromS === options.fromS && options.prepared.toS === options.toS ? options.prepared : undefined;
  const span = prepared?.span ?? chooseSpan(rec, options.fromS, options.toS);
  const n0 = span.end - span.start;
  if (n0 < 5) {
    throw new DataError({ text: T('spanTooShort', { n: n0 }) });
  }
  let part = viewRecording(rec, span.start, span.end);
  const t = part.timeS;
  const fromS = t[0];
  const toS = t[t.length - 1];
  const notes: CoreText[] = [span.reason];
  const wanted = options.axes ?? AXIS_NAMES;
  // One series for all six axes, or (imports with each sensor on its own clock) one per sensor
  const groups: SensorSeries[] = [];
  if (rec.native) {
    for (const sensor of ['acc', 'gyro'] as const) {
      if (!wanted.some((a) => a.startsWith(sensor))) continue;
      groups.push(ownClockSeries(rec, sensor, fromS, toS, options.calibration, taus, estimator));
    }
    const [acc, gyro] = [groups.find((g) => g.sensor === 'acc'), groups.find((g) => g.sensor === 'gyro')];
    notes.push(T('ownClocks', { acc: acc ? (1 / acc.series.tau0S).toFixed(3) : '—', gyro: gyro ? (1 / gyro.series.tau0S).toFixed(3) : '—' }));
  } else {
    const rawColumns = channelColumns(part);
    if (options.calibration) part = compensateRecording(part, options.calibration);
    // Only the axes asked for go on the grid (a job of one sensor's axes may be handed the
    // other sensor's columns empty: worker/movable-recording.ts); column c at index c.
    const all = channelColumns(part);
    const picked = uniformSeries(part.timeS, wanted.map((a) => all[AXIS_NAMES.indexOf(a)]), prepared?.timing);
    const columns: Column[] = [];
    wanted.forEach((a, j) => (columns[AXIS_NAMES.indexOf(a)] = picked.columns[j]));
    const series = { ...picked, columns };
    const samples = picked.columns[0].length;
    groups.push({ sensor: 'both', series, samples, raw: rawColumns, grid: gridOf(samples, series, taus, estimator), offset: 0, startS: fromS, endS: toS });
  }
  for (const g of groups) {
    const note = g.sensor === 'both' ? g.series.note : T('sensorNote', { sensor: T(g.sensor === 'acc' ? 'sensorAcc' : 'sensorGyro'), note: g.series.note });
    notes.push(note, ...g.grid.notes);
  }
  if (options.calibration) notes.push(T('compensatedWith', { name: options.calibration.name ?? T('unnamedProfile') }));
  if (options.recordNotes !== false) notes.push(...allanMotionNotes(rec, fromS, toS, options.stillness)); // issue 14: stillness
  const axes = {} as Record<AxisName, AllanAxis>;
  wanted.forEach((name, k) => {
    const c = AXIS_NAMES.indexOf(name);
    const g = groups.find((x) => x.sensor === 'both' || x.sensor === (c < 3 ? 'acc' : 'gyro'))!;
    const onPoint = (f: number) => {
      if (isCancelled?.()) throw new AllanCancelled();
      onProgress?.((k + f) / wanted.length);
    };
    const col = c - g.offset;
    axes[name] = analyzeAxis(g.series.columns[col], g.raw[col], g.series.tau0S, g.grid.m, estimator, c < 3 ? 'm/s^2' : 'deg/s', allanScratch(g.samples + 1, g.grid.m.length), onPoint);
  });
  const main = groups[0];
  const n = main.samples;
  // n slots of τ0 last n·τ0 = last − first + τ0: the one definition of a duration (recording/duration.ts)
  const lengthS = n * main.series.tau0S;
  return {
    sample_rate_hz: 1 / main.series.tau0S,
    duration_s: lengthS,
    estimator,
    taus,
    span: {
      start_s: main.startS,
      end_s: main.endS,
      duration_s: lengthS,
      samples: n,
      reason: span.reason,
      timing: main.series.timing,
      jitter_ms: main.series.jitterS * 1000,
      missed_frames: main.series.missedFrames,
      doubled_frames: main.series.doubledFrames,
      gaps_in_record: span.gaps.length,
    },
    ...(rec.native ? { clocks: Object.fromEntries(groups.map((g) => [g.sensor, clockOf(g)])) } : {}),
    calibration: options.calibration ? (options.calibration.name ?? 'calibration profile') : null,
    axes,
    notes,
  };
}

/** A uniform series for some axes: all six ('both', offset 0) or one sensor's three. */
interface SensorSeries {
  sensor: 'both' | 'acc' | 'gyro';
  series: UniformSeries;
  /** Samples of each of its columns (on the grid). */
  samples: number;
  raw: Column[];
  grid: { m: number[]; notes: CoreText[] };
  /** Index of the series' first column among the six axes. */
  offset: number;
  startS: number;
  endS: number;
}

/** The τ grid of a series of n samples. */
function gridOf(n: number, series: UniformSeries, taus: TauSpec, estimator: AllanEstimator) {
  const grid = tauGrid(n, series.tau0S, taus, estimator);
  if (grid.m.length === 0) throw new DataError({ text: T('noTauFits', { n }), field: 'taus' });
  return grid;
}

/**
 * One sensor's own samples within [fromS, toS] (the span chosen on the merged timeline), its
 * longest gap-free part, compensated with that sensor's part of the profile, on its own clock.
 */
function ownClockSeries(
  rec: Recording, sensor: 'acc' | 'gyro', fromS: number, toS: number,
  calibration: CalibrationProfile | undefined, taus: TauSpec, estimator: AllanEstimator,
): SensorSeries {
  const stream = rec.native![sensor];
  const own = chooseSpanOf(stream.timeS, rec.gaps, fromS, toS);
  if (own.end - own.start < 5) throw new DataError({ text: T('spanTooShort', { n: own.end - own.start }) });
  const timeS = stream.timeS.subarray(own.start, own.end);
  const raw = stream.values.map((c) => c.subarray(own.start, own.end) as Column);
  const cols = calibration ? compensateColumns(raw as Vec3Columns, sensor === 'acc' ? calibration.accel : calibration.gyro) : raw;
  const series = uniformSeries(timeS, cols);
  const samples = series.columns[0].length;
  return { sensor, series, samples, raw, grid: gridOf(samples, series, taus, estimator), offset: sensor === 'acc' ? 0 : 3, startS: timeS[0], endS: timeS[timeS.length - 1] };
}

/** What one sensor's own clock gave the analysis (imports with `Recording.native`). */
export interface AllanClock {
  sample_rate_hz: number;
  samples: number;
  start_s: number;
  end_s: number;
  timing: UniformSeries['timing'];
  jitter_ms: number;
  missed_frames: number;
  doubled_frames: number;
}

function clockOf(g: SensorSeries): AllanClock {
  return {
    sample_rate_hz: 1 / g.series.tau0S,
    samples: g.samples,
    start_s: g.startS,
    end_s: g.endS,
    timing: g.series.timing,
    jitter_ms: g.series.jitterS * 1000,
    missed_frames: g.series.missedFrames,
    doubled_frames: g.series.doubledFrames,
  };
}

function analyzeAxis(
  y: Column,
  raw: Column,
  tau0S: number,
  ms: number[],
  estimator: AllanEstimator,
  unit: RateUnit,
  scratch: Float64Array,
  onPoint: (fraction: number) => void,
): AllanAxis {
  const curve = allanDeviation(y, tau0S, ms, estimator, scratch, onPoint);
  const conf = allanConfidence(y, curve, estimator, undefined, scratch); // scratch holds y's phase
  const notes: CoreText[] = [];
  const constant = curve.adev.every((v) => v === 0);
  if (constant) notes.push(T('constantSignal'));
  const id = identifyNoise({ tauS: curve.tauS, adev: curve.adev, adevLow: conf.adevLow, adevHigh: conf.adevHigh, reliable: conf.reliable }, unit);
  if (!constant) notes.push(...id.notes);
  const rounding = roundingInfo(raw, tau0S, id.coefficients, notes);
  const reliableAdev = curve.adev.filter((v, i) => conf.reliable[i] && v > 0);
  const white = id.coefficients.white_noise?.value ?? 0;
  const bias = id.coefficients.bias_instability?.value ?? null;
  const lengthForFloor = recordLengthForFloor(white, bias, reliableAdev.length ? Math.min(...reliableAdev) : undefined, y.length * tau0S);
  if (!bias && lengthForFloor) {
    notes.push(T('noFloor', { minimum: formatHours(lengthForFloor.minimum_s), recommended: formatHours(lengthForFloor.recommended_s) }));
  }
  let valleyMissing: AllanAxis['valley_missing'] = null;
  if (!id.valley_reading && !constant) {
    // the length for a floor below the lowest σ seen (a lower bound: no valley means B is smaller)
    const need = recordLengthForFloor(white, null, reliableAdev.length ? Math.min(...reliableAdev) : undefined, y.length * tau0S);
    valleyMissing = need
      ? { text: T('noValley', { minimum: formatHours(need.minimum_s) }), minimum_s: need.minimum_s, recommended_s: need.recommended_s }
      : { text: T('noValleyNoLength'), minimum_s: null, recommended_s: null };
  }
  return {
    unit,
    taus_s: curve.tauS,
    m: curve.m,
    adev: curve.adev,
    adev_low: conf.adevLow,
    adev_high: conf.adevHigh,
    clusters: curve.clusters,
    edf: conf.edf,
    alpha: conf.alpha.map((a) => (a === null ? null : a + 0)), // + 0 turns −0 into 0
    ci_method: conf.method,
    reliable: conf.reliable,
    coefficients: id.coefficients,
    valley_reading: id.valley_reading,
    valley_missing: valleyMissing,
    fit: id.fit,
    rounding,
    record_length_for_floor: lengthForFloor,
    notes,
  };
}

/** Samples [start, end) of `rec` as views (no copy: an 8-hour record is 160 MB of columns). */
function viewRecording(rec: Recording, start: number, end: number): Recording {
  const cut = (c: Column) => c.subarray(start, end) as Column;
  return { ...rec, timeS: rec.timeS.subarray(start, end), accMps2: rec.accMps2.map(cut) as Vec3Columns, gyroDps: rec.gyroDps.map(cut) as Vec3Columns };
}

/** 20 000 samples show a rounding grid and keep the scan cheap (the stillness check scans as many). */
const QUANTIZATION_SCAN = 20_000;

function roundingInfo(raw: Column, tau0S: number, coefficients: Coefficients, notes: CoreText[]): RoundingInfo | null {
  // detectQuantization's step and count; the same scan as the stillness check's (cached, issue 18)
  const q = quantizationStepOf(raw.subarray(0, QUANTIZATION_SCAN) as Column);
  if (q.step === null) return null;
  const whiteEq = q.step * Math.sqrt(tau0S / 12);
  const quantEq = (q.step * tau0S) / Math.sqrt(12);
  const white = coefficients.white_noise?.value;
  const dominates = white !== undefined && white < 1.2 * whiteEq;
  notes.push(T('rounded', { step: q.step, distinct: q.distinctValues, white: whiteEq.toPrecision(3) }));
  if (dominates) notes.push(T('roundingDominates'));
  const Q = coefficients.quantization?.value;
  if (Q !== undefined) notes.push(T('quantizationVsStep', { q: Q.toPrecision(3), equivalent: quantEq.toPrecision(3) }));
  return { step: q.step, white_noise_equivalent: whiteEq, quantization_equivalent: quantEq, dominates_white_noise: dominates };
}

function formatHours(s: number): CoreText {
  return s >= 3600 ? T('hours', { n: (s / 3600).toPrecision(2) }) : T('minutes', { n: Math.ceil(s / 60) });
}
