import type { CalibrationProfile } from '../core/calibration/profile.ts';
import { parseProfile } from '../core/calibration/profile-io.ts';
import type { DriftResult } from '../core/ins/drift.ts';
import { driftRun, type DriftRunRequest } from '../core/ins/drift-run.ts';
import type { DriftPrediction } from '../core/ins/drift-prediction.ts';
import type { Recording } from '../core/recording/recording.ts';
import { sessionRecording } from './api-sessions.ts';
import { checkCancelled, isCancelled, yieldToEvents } from './jobs.ts';
import { profileById } from './profiles.ts';
import { guarded, type ProgressFn, type WorkerResult } from './result.ts';
import { recordStillness } from './stillness-memo.ts';
import { DataError } from '../core/errors.ts';
import { WORKER_TEXTS as T } from './texts.ts';
import type { StillnessView } from './api-leveling.ts';

export type { DriftNoise, DriftPrediction } from '../core/ins/drift-prediction.ts';
export { profileNoise, predictDrift as predict } from '../core/ins/drift-prediction.ts';

/** Which error model compensates the data: none (raw only), a stored profile, or the simulator's truth. */
export type DriftProfileChoice = { kind: 'none' } | { kind: 'stored'; id: string } | { kind: 'truth' };

/** The core's request (src/core/ins/drift-run.ts) with the profile chosen by id or as the truth. */
export interface DriftRequest extends Omit<DriftRunRequest, 'profile' | 'stillness'> {
  profile: DriftProfileChoice;
}

export interface DriftSessionResult {
  raw: DriftResult;
  compensated: DriftResult | null;
  profileName: string | null;
  profileSource: 'stored' | 'truth' | null;
  /** Null without a profile: there is nothing to predict from. */
  prediction: DriftPrediction | null;
  /** Whole session length and the span handed to the INS, s. */
  sessionDurationS: number;
  usedDurationS: number;
  /** Where the phone moved in the whole session, and its longest still span (session seconds). */
  stillness: StillnessView;
}

/** Experiment 4: strapdown drift of a still session, raw and compensated side by side. */
export const driftApi = {
  driftSession(sessionId: string, request: DriftRequest, jobId: number, onProgress: ProgressFn): Promise<WorkerResult<DriftSessionResult>> {
    return guarded(jobId, () => driftSession(sessionId, request, jobId, onProgress));
  },
};

async function driftSession(sessionId: string, req: DriftRequest, jobId: number, onProgress: ProgressFn): Promise<DriftSessionResult> {
  onProgress(0, 'reading');
  const full = await sessionRecording(sessionId);
  checkCancelled(jobId);
  const { profile, source } = await chosenProfile(full, req.profile);
  // The runs are synchronous: a cancel posted meanwhile is seen between them (`between`), and
  // the kernel's own isCancelled poll catches a cancel flagged before a run started.
  const run = await driftRun(full, { ...req, profile, stillness: recordStillness(full) }, {
    onProgress: (f, phase) => onProgress(f, phase === 'raw' ? 'raw-run' : 'compensated-run'),
    isCancelled: () => isCancelled(jobId),
    between: async () => {
      await yieldToEvents();
      checkCancelled(jobId);
    },
  });
  onProgress(1, 'done');
  const still = run.stillness;
  return {
    raw: run.raw,
    compensated: run.compensated,
    profileName: profile ? (profile.name ?? 'calibration profile') : null,
    profileSource: profile ? source : null,
    prediction: run.prediction,
    sessionDurationS: run.sessionDurationS,
    usedDurationS: run.usedDurationS,
    stillness: { startS: still.startS, endS: still.endS, moving: still.moving, longestStill: still.longestStill, stillFraction: still.stillFraction },
  };
}

async function chosenProfile(rec: Recording, choice: DriftProfileChoice): Promise<{ profile?: CalibrationProfile; source: 'stored' | 'truth' | null }> {
  if (choice.kind === 'stored') return { profile: await profileById(choice.id), source: 'stored' };
  if (choice.kind === 'truth') {
    const text = rec.meta.extra?.truth;
    if (!text) throw new DataError({ text: T('noTruthProfile') });
    return { profile: parseProfile(text, 'simulated truth profile'), source: 'truth' };
  }
  return { source: null };
}
