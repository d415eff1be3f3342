import type { CalibrationProfile } from '../calibration/profile.ts';
import { DataError } from '../errors.ts';
import { durationS, indexRange, sliceRecording, type Recording } from '../recording/recording.ts';
import { detectStillness, longestStillWithin, type StillnessReport } from '../stillness/detect.ts';
import { longestStillText, movedText } from '../stillness/describe.ts';
import { STILLNESS_TEXTS } from '../stillness/texts.ts';
import type { AttitudeDeg } from './alignment.ts';
import { DEFAULT_TABLE_TIMES_S, runDrift, type DriftOptions, type DriftResult } from './drift.ts';
import { driftReportTimesS } from './report-times.ts';
import { predictDrift, type DriftPrediction } from './drift-prediction.ts';
import { INS_TEXTS as T } from './texts.ts';

/**
 * Experiment 4 assembled once, for the app's worker and the CLI alike (issue 16): which samples
 * (the span, the first seconds), the stillness check of the whole record, the raw run, the
 * compensated run with the profile, and what the profile predicts for the raw run. The callers
 * only read their input (a stored session, a file), choose the profile and present the result.
 */
export interface DriftRunRequest {
  latDeg: number;
  heightM: number;
  /** Entered attitude (app convention); when absent: leveling over `alignS` plus `headingDeg`. */
  attitude?: AttitudeDeg;
  alignS?: number;
  headingDeg?: number;
  holdHeight?: boolean;
  everyS?: number;
  tableTimesS?: number[];
  /** Without tableTimesS: the table's times from the run's length (driftReportTimesS; the default), or with false the fixed 30, 60, 120 s. */
  tableTimesFromLength?: boolean;
  /** Only [fromS, toS] (recording seconds): a still span picked by the student (docs/stillness.md). */
  fromS?: number;
  toS?: number;
  /** Integrate only the first `durationS` seconds of that span (default: all of it). */
  durationS?: number;
  /** When given, a second run compensates the data with it, and it predicts the raw drift. */
  profile?: CalibrationProfile;
  /** detectStillness(rec), when the caller has it already (the app's worker: stillness-memo.ts). */
  stillness?: StillnessReport;
}

export type DriftRunPhase = 'raw' | 'compensated';

export interface DriftRunHooks {
  /** Overall fraction 0..1 (the raw run is the first half when there are two runs). */
  onProgress?: (fraction: number, phase: DriftRunPhase) => void;
  /** Polled by the mechanization (a run then stops with reason 'cancelled'). */
  isCancelled?: () => boolean;
  /** Awaited before and after each run: the worker yields to its messages and throws on a cancel there. */
  between?: () => Promise<void>;
}

export interface DriftRun {
  raw: DriftResult;
  compensated: DriftResult | null;
  /** Null without a profile: there is nothing to predict from. */
  prediction: DriftPrediction | null;
  /** The stillness check of the whole record (not only the span). */
  stillness: StillnessReport;
  /** Whole record length and the span handed to the INS, s. */
  sessionDurationS: number;
  usedDurationS: number;
  /** The span handed to the INS, recording seconds. */
  usedStartS: number;
  usedEndS: number;
}

/** The drift test of `rec` as the request asks: both runs and the prediction (see the module doc). */
export async function driftRun(rec: Recording, req: DriftRunRequest, hooks: DriftRunHooks = {}): Promise<DriftRun> {
  const stillness = req.stillness ?? detectStillness(rec);
  const used = firstSeconds(spanOf(rec, req.fromS, req.toS), req.durationS);
  // the table's times: as asked, or chosen from the run's length (report-times.ts; the app asks so)
  // the app's screen and the CLI alike: times from the run's length unless asked otherwise
  const tableTimesS = req.tableTimesS ?? (req.tableTimesFromLength === false ? DEFAULT_TABLE_TIMES_S : driftReportTimesS(durationS(used)));
  const options: DriftOptions = {
    latDeg: req.latDeg,
    heightM: req.heightM,
    attitude: req.attitude,
    alignS: req.alignS,
    headingDeg: req.headingDeg,
    holdHeight: req.holdHeight,
    everyS: req.everyS,
    tableTimesS,
    stillness,
  };
  const profile = req.profile;
  const share = profile ? 0.5 : 1;
  const between = hooks.between ?? (() => Promise.resolve());
  await between();
  const raw = runDrift(used, options, (f) => hooks.onProgress?.(f * share, 'raw'), hooks.isCancelled);
  await between();
  let compensated: DriftResult | null = null;
  if (profile) {
    compensated = runDrift(used, { ...options, profile }, (f) => hooks.onProgress?.(share + f * share, 'compensated'), hooks.isCancelled);
    await between();
  }
  const prediction = profile ? predictDrift(profile, compensated ?? raw, raw.series.t_s, tableTimesS) : null;
  const t = used.timeS;
  return {
    raw,
    compensated,
    prediction,
    stillness,
    sessionDurationS: durationOf(rec),
    usedDurationS: durationOf(used),
    usedStartS: t[0],
    usedEndS: t[t.length - 1],
  };
}

/**
 * The drift test's truth is zero motion: a DataError naming where the phone moved inside the
 * integrated span and the longest still span there (the CLI refuses; the app shows the spans).
 */
export function driftMotionProblem(run: DriftRun, file?: string): DataError | null {
  if (!run.raw.moving.length) return null;
  const longest = longestStillWithin(run.stillness, run.usedStartS, run.usedEndS) ?? run.stillness.longestStill;
  return new DataError({ file, text: STILLNESS_TEXTS('driftRefused', { moved: movedText(run.raw.moving), longest: longestStillText(longest) }) });
}

/** Samples of [fromS, toS] (either may be absent); the recording itself when neither is given. */
function spanOf(rec: Recording, fromS: number | undefined, toS: number | undefined): Recording {
  if ((fromS === undefined && toS === undefined) || rec.timeS.length === 0) return rec;
  const [start, end] = indexRange(rec.timeS, fromS ?? -Infinity, toS ?? Infinity);
  if (end - start < 2) throw new DataError({ field: 'from', text: T('spanEmpty', { from: String(fromS ?? ''), to: String(toS ?? ''), n: Math.max(0, end - start) }) });
  return start === 0 && end === rec.timeS.length ? rec : sliceRecording(rec, start, end);
}

function firstSeconds(rec: Recording, durationS: number | undefined): Recording {
  if (durationS === undefined || !(durationS > 0) || rec.timeS.length === 0) return rec;
  const [, end] = indexRange(rec.timeS, rec.timeS[0], rec.timeS[0] + durationS);
  return end >= rec.timeS.length ? rec : sliceRecording(rec, 0, end);
}

const durationOf = (r: Recording) => (r.timeS.length > 1 ? r.timeS[r.timeS.length - 1] - r.timeS[0] : 0);
