import { DataError } from '../errors.ts';
import type { Gap, Recording, RecordingMeta, SensorStream, SourceFormat } from '../recording/recording.ts';
import type { SourceUnit } from './columns.ts';
import { medianInterval, type MergeResult, type TimedVec3 } from './merge.ts';
import { IMPORT_TEXTS as T } from './texts.ts';

/** Wire names of the import formats (`detectFormat`, meta.extra.import_format). */
export type ImportFormat = 'phyphox-zip' | 'phyphox-csv' | 'sensor-logger-zip' | 'inertial-lab-csv';

/** What was read from one source stream (accelerometer or gyroscope). */
export interface StreamInfo {
  /** File (ZIP entry) the stream came from. */
  file: string;
  /** Header cells of x, y, z. */
  columns: string[];
  unit: SourceUnit;
  /** Samples read (after skipping missing rows). */
  samples: number;
  /** Source time unit → seconds factor (1 for phyphox, 1e-9 for Sensor Logger ns). */
  timeToS: number;
  time: Float64Array;
  skippedRows: number;
  duplicateRows: number;
}

export interface AssembleInput {
  importFormat: ImportFormat;
  sourceFormat: SourceFormat;
  fileName: string;
  merged: MergeResult;
  acc: StreamInfo;
  gyro: StreamInfo;
  accScale: number;
  gyroScale: number;
  /** Seconds since the source's zero for each merged sample (merged.time converted exactly). */
  timeS: Float64Array;
  /** The two streams as read (source time unit, source values) and the time conversion. */
  raw: { acc: TimedVec3; gyro: TimedVec3 };
  /** Source time → seconds since the source's zero (the conversion that made `timeS`). */
  sourceToS: (t: number) => number;
  /** Gaps in the same (source-zero) seconds as `timeS`. */
  gaps: Gap[];
  /** Epoch ms of the source's zero, when known. */
  zeroEpochMs?: number;
  meta: Omit<RecordingMeta, 'sourceFormat'>;
  extra: Record<string, string>;
}

/** English, kept in meta.extra.merge (provenance); describeImport gives it back as `T('mergeGyroOntoAcc')`. */
export const MERGE_METHOD = T('mergeGyroOntoAcc').text;

/**
 * The merged Recording: times rebased so that sample 0 is at 0 s (startEpochMs is the wall
 * clock of sample 0, as RecordingMeta says), Float64 columns, provenance in meta.extra.
 */
export function assembleRecording(a: AssembleInput): Recording {
  const n = a.timeS.length;
  if (n === 0) {
    throw new DataError({ file: a.fileName, text: T('noOverlap', { acc: a.acc.file, gyro: a.gyro.file }) });
  }
  const t0 = a.timeS[0];
  const timeS = a.timeS;
  for (let i = 0; i < n; i++) timeS[i] -= t0;
  const end = timeS[n - 1];
  const gaps = a.gaps
    .map((g) => ({ ...g, startS: g.startS - t0, endS: g.endS - t0 }))
    .filter((g) => g.endS >= 0 && g.startS <= end);
  const m = a.merged;
  const extra: Record<string, string> = {
    import_format: a.importFormat,
    import_file: a.fileName,
    ...streamExtra('acc', a.acc),
    ...streamExtra('gyro', a.gyro),
    acc_scale: String(a.accScale),
    gyro_scale: String(a.gyroScale),
    merge: MERGE_METHOD,
    merge_dropped_before: String(m.droppedBefore),
    merge_dropped_after: String(m.droppedAfter),
    merge_dropped_in_gyro_gaps: String(m.droppedInGyroGaps),
    time_offset_s: String(t0),
    ...a.extra,
  };
  // each sensor on its own clock when the gyro had to be resampled (issue 14): for the Allan test
  const native = m.interpolated
    ? { acc: ownStream(a.raw.acc, a.accScale, a.sourceToS, t0), gyro: ownStream(a.raw.gyro, a.gyroScale, a.sourceToS, t0) }
    : undefined;
  if (native) extra.native_streams = 'acc gyro';
  const g = meanMagnitude(m.acc);
  if (!(g > 7 && g < 12.5)) {
    // English in meta (it is saved and exported with the recording); describeImport gives the CoreText
    extra.warning_acc_magnitude = T('warnAccMagnitude', { g: g.toPrecision(4) }).text;
  }
  return {
    timeS,
    accMps2: m.acc,
    gyroDps: m.gyro,
    steps: [],
    gaps,
    meta: {
      ...a.meta,
      sourceFormat: a.sourceFormat,
      ...(a.zeroEpochMs !== undefined ? { startEpochMs: a.zeroEpochMs + t0 * 1000 } : {}),
      extra,
    },
    ...(native ? { native } : {}),
  };
}

/** A stream on its own clock, scaled into the recording's units and rebased like its time. */
function ownStream(v: TimedVec3, scale: number, toS: (t: number) => number, t0: number): SensorStream {
  const n = v.time.length;
  const timeS = new Float64Array(n);
  for (let i = 0; i < n; i++) timeS[i] = toS(v.time[i]) - t0;
  const scaled = (c: Float64Array) => {
    const out = new Float64Array(n);
    for (let i = 0; i < n; i++) out[i] = c[i] * scale;
    return out;
  };
  return { timeS, values: [scaled(v.x), scaled(v.y), scaled(v.z)] };
}

function streamExtra(role: 'acc' | 'gyro', s: StreamInfo): Record<string, string> {
  const dt = medianInterval(s.time) * s.timeToS;
  const out: Record<string, string> = {
    [`${role}_stream`]: s.file,
    [`${role}_columns`]: s.columns.join(' | '),
    [`${role}_unit_source`]: s.unit,
    [`${role}_samples_source`]: String(s.samples),
    [`${role}_rate_hz`]: Number.isFinite(dt) && dt > 0 ? String(1 / dt) : '',
  };
  if (s.skippedRows) out[`${role}_skipped_missing_rows`] = String(s.skippedRows);
  if (s.duplicateRows) out[`${role}_skipped_duplicate_rows`] = String(s.duplicateRows);
  return out;
}

/** Mean |f| over the first samples (cheap sanity check of units: ≈ 9.8 m/s² when mostly still). */
function meanMagnitude(acc: [Float64Array, Float64Array, Float64Array]): number {
  const n = Math.min(acc[0].length, 20_000);
  let sum = 0;
  for (let i = 0; i < n; i++) sum += Math.hypot(acc[0][i], acc[1][i], acc[2][i]);
  return sum / n;
}
