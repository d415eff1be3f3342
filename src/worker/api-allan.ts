import type { AllanOptions, AllanResult } from '../core/allan/analyze.ts';
import { AXIS_NAMES, mergeAllanResults, type AxisName } from '../core/allan/merge.ts';
import { chooseSpan } from '../core/allan/span.ts';
import type { AllanEstimator, TauSpec } from '../core/allan/tau-grid.ts';
import { DataError } from '../core/errors.ts';
import type { CoreText } from '../core/text.ts';
import type { Recording } from '../core/recording/recording.ts';
import type { NoiseTruth } from '../core/sim/simulate.ts';
import type { AllanJobMessage } from './allan-job.ts';
import { sessionRecording } from './api-sessions.ts';
import { CancelledError, checkCancelled, isCancelled, yieldToEvents } from './jobs.ts';
import { profileById } from './profiles.ts';
import { guarded, type ProgressFn, type WorkerResult } from './result.ts';
import { prepareStillness, recordStillness } from './stillness-memo.ts';
import { movableRecording } from './movable-recording.ts';
import { prepareSpanLater, recordSpan } from './span-memo.ts';
import { WORKER_TEXTS as T } from './texts.ts';

/** What the Allan screen asks for (AllanOptions with a stored profile id instead of the profile). */
export interface AllanRunOptions {
  taus?: TauSpec;
  estimator?: AllanEstimator;
  fromS?: number;
  toS?: number;
  /** profile-store id; absent = raw. */
  profileId?: string;
}

/** The simulator's noise truth of an example session (base units, simulate.ts NoiseTruth). */
export interface AllanTruth {
  accel: NoiseTruth;
  gyro: NoiseTruth;
  preset: string | null;
  provenance: string | null;
}

export interface AllanSessionResult {
  sessionName: string;
  profileName: string | null;
  result: AllanResult;
  truth: AllanTruth | null;
  /**
   * Seconds the analysis itself took, in its job (the slower of two): from the job's receipt of
   * the recording to its result, without the job's start or the moves. Read by the bench
   * (bench/browser/allan-run.ts) from the results' `data-job-compute-s`.
   */
  jobComputeS: number;
}

/** The span analyzeAllan would use (the longest gap-free one within from/to), before running. */
export interface AllanSpanProposal {
  start_s: number;
  end_s: number;
  reason: CoreText;
  gaps: number;
  record_start_s: number;
  record_end_s: number;
  /** How long the span lasts, s (last − first + one period: core/recording/duration.ts). */
  duration_s: number;
}

/** Experiment 1, the Allan variance test, in the worker. */
export const allanApi = {
  allanSession(sessionId: string, options: AllanRunOptions, jobId: number, onProgress: ProgressFn): Promise<WorkerResult<AllanSessionResult>> {
    return guarded(jobId, () => allanSession(sessionId, options, jobId, onProgress));
  },

  allanProposeSpan(sessionId: string, { fromS, toS }: { fromS?: number; toS?: number } = {}): Promise<WorkerResult<AllanSpanProposal>> {
    return guarded(undefined, async () => {
      const rec = await sessionRecording(sessionId);
      const span = chooseSpan(rec, fromS, toS);
      // for the Run that follows: its record notes, and its span and timing
      prepareStillness(rec);
      if (!rec.native) prepareSpanLater(rec, fromS, toS, span);
      const t = rec.timeS;
      return {
        start_s: t[span.start],
        end_s: t[Math.max(span.start, span.end - 1)],
        reason: span.reason,
        gaps: span.gaps.length,
        record_start_s: t[0],
        record_end_s: t[t.length - 1],
        duration_s: span.durationS,
      };
    });
  },
};

async function allanSession(sessionId: string, opts: AllanRunOptions, jobId: number, onProgress: ProgressFn): Promise<AllanSessionResult> {
  onProgress(0, 'reading');
  const rec = await sessionRecording(sessionId);
  const calibration = await profileById(opts.profileId);
  await yieldToEvents(); // a cancel pressed while reading arrives here
  checkCancelled(jobId);
  // the record notes' stillness: ready when the span proposal ran (prepareStillness), else here
  const stillness = recordStillness(rec);
  // the span and its timing: made by the proposal for these From/To (span-memo.ts), else here
  const prepared = rec.native ? undefined : recordSpan(rec, opts.fromS, opts.toS);
  await yieldToEvents();
  checkCancelled(jobId);
  const options: AllanOptions = { taus: opts.taus, estimator: opts.estimator, fromS: opts.fromS, toS: opts.toS, calibration, stillness, prepared };
  const { result, computeS } = await runAnalysis(rec, options, jobId, (f) => onProgress(0.02 + 0.98 * f, 'computing'));
  onProgress(1, 'done');
  return {
    sessionName: rec.meta.name ?? 'session',
    profileName: calibration ? (calibration.name ?? 'calibration profile') : null,
    result,
    truth: allanTruth(rec.meta.extra),
    jobComputeS: computeS,
  };
}

/**
 * analyzeAllan in one-shot nested workers when the platform has them: the accelerometer and the
 * gyro axes in two workers at once on devices with four cores or more, and cancel = terminate, at once. Without Worker it runs here, and a
 * cancel is seen only between steps (tests, old engines).
 */
function runAnalysis(rec: Recording, options: AllanOptions, jobId: number, onProgress: (f: number) => void): Promise<{ result: AllanResult; computeS: number }> {
  if (typeof Worker !== 'function') {
    return import('./in-thread-allan.ts').then(async (m) => {
      const t0 = performance.now();
      const result = await m.analyzeInThread(rec, options, onProgress, () => isCancelled(jobId));
      return { result, computeS: (performance.now() - t0) / 1000 };
    });
  }
  const cores = (self as unknown as { navigator?: { hardwareConcurrency?: number } }).navigator?.hardwareConcurrency ?? 1;
  // ≥ 4: phones have 6–8 real cores; on 2 logical CPUs that are one hyperthreaded core the two
  // memory-bound kernels measured no faster than one (2-vCPU Xeon, 2026-12-12). A recording
  // with each sensor on its own clock stays in one job: its notes name both clocks and each
  // sensor's timing, which mergeAllanResults (first part's notes) would cut to one sensor's.
  const split = cores >= 4 && !rec.native;
  const groups: (readonly AxisName[])[] = split ? [AXIS_NAMES.slice(0, 3), AXIS_NAMES.slice(3)] : [AXIS_NAMES];
  const fractions = groups.map(() => 0);
  const jobs = groups.map(() => new Worker(new URL('./allan-job.ts', import.meta.url), { type: 'module' }));
  return new Promise<{ result: AllanResult; computeS: number }>((resolve, reject) => {
    const parts: AllanResult[] = [];
    let computeS = 0;
    const finish = () => {
      clearInterval(poll);
      for (const j of jobs) j.terminate();
    };
    // The cancel message reaches this (idle) worker; poll for it and stop the jobs.
    const poll = setInterval(() => {
      if (isCancelled(jobId)) {
        finish();
        reject(new CancelledError());
      }
    }, 50);
    jobs.forEach((job, k) => {
      job.onmessage = (e: MessageEvent<AllanJobMessage>) => {
        const m = e.data;
        if (m.type === 'progress') {
          fractions[k] = m.fraction;
          return onProgress(fractions.reduce((a, b) => a + b, 0) / jobs.length);
        }
        if (m.type === 'error') {
          finish();
          return reject(m.problem ? new DataError(m.problem) : new Error(m.message));
        }
        parts[k] = m.result; // in group order, whichever finishes first: the merge keeps part 0's record notes
        computeS = Math.max(computeS, m.computeS);
        if (parts.filter(Boolean).length === jobs.length) {
          finish();
          resolve({ result: mergeAllanResults(parts), computeS });
        }
      };
      job.onerror = (e) => {
        finish();
        reject(new DataError({ text: T('allanStopped', { why: e.message || T('workerError') }) }));
      };
      // moved, not cloned, and only the sensors of the job's axes (movable-recording.ts): the
      // record notes read options.stillness; the merge keeps part 0's record notes
      const own = movableRecording(rec, options.stillness ? sensorsOf(groups[k]) : undefined);
      job.postMessage({ rec: own.rec, options: { ...options, axes: groups[k], recordNotes: k === 0 } }, own.transfer);
    });
  });
}

/** The sensors whose samples Allan axes read: acc_* the accelerometer's, gyro_* the gyro's. */
function sensorsOf(axes: readonly AxisName[]): ('acc' | 'gyro')[] {
  return (['acc', 'gyro'] as const).filter((s) => axes.some((a) => a.startsWith(s)));
}

/** The noise truth in `meta.extra.truth` (example sessions), or null when absent or malformed. */
export function allanTruth(extra: Record<string, string> | undefined): AllanTruth | null {
  if (!extra?.truth) return null;
  try {
    const t = JSON.parse(extra.truth) as { noise?: { accel?: NoiseTruth; gyro?: NoiseTruth }; scenario?: { preset?: string; provenance?: string } };
    const ok = (n: NoiseTruth | undefined): n is NoiseTruth => !!n && Array.isArray(n.n) && n.n.length === 3 && Array.isArray(n.b) && Array.isArray(n.k);
    if (!ok(t.noise?.accel) || !ok(t.noise?.gyro)) return null;
    return { accel: t.noise.accel, gyro: t.noise.gyro, preset: t.scenario?.preset ?? null, provenance: t.scenario?.provenance ?? null };
  } catch {
    return null;
  }
}
