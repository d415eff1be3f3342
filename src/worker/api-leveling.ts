import type { CalibrationProfile } from '../core/calibration/profile.ts';
import type { LevelStepResult } from '../core/leveling/level-steps.ts';
import { levelRun } from '../core/leveling/level-run.ts';
import type { Recording } from '../core/recording/recording.ts';
import { LEVELING_POSES } from '../core/sim/scenarios.ts';
import { labDb } from '../storage/db.ts';
import { closeSession, getSession } from '../storage/session-store.ts';
import { sessionRecording } from './api-sessions.ts';
import { profileById } from './profiles.ts';
import { guarded, type WorkerResult } from './result.ts';
import { recordStillness } from './stillness-memo.ts';
import { DataError } from '../core/errors.ts';
import { WORKER_TEXTS as T } from './texts.ts';
import type { MovingSpan, TimeSpan } from '../core/stillness/detect.ts';
import { movedText } from '../core/stillness/describe.ts';
import { STILLNESS_TEXTS } from '../core/stillness/texts.ts';
import type { CoreText } from '../core/text.ts';

/**
 * Experiment 3 (initial leveling) in the worker. Reference angles entered by the student are
 * stored with the session in `meta.extra` as strings, one key per step and angle:
 * `ref_<label>_roll_deg` and `ref_<label>_pitch_deg` (e.g. `ref_pos1_roll_deg = "12.5"`), so
 * they travel with the session into the CSV export's metadata lines and back on import.
 */
export type ReferenceSource = 'student' | 'simulated truth';

export interface LevelReference {
  rollDeg: number | null;
  pitchDeg: number | null;
  source: ReferenceSource;
}

export interface EnteredReference {
  rollDeg: number | null;
  pitchDeg: number | null;
}

export interface LevelSessionOptions {
  gravityMps2: number;
  /** A stored calibration profile (profile-store id); absent = raw only. */
  profileId?: string;
  /** Compensate with the simulator's truth (example sessions only). */
  truthProfile?: boolean;
  /** Only [fromS, toS] (session seconds): steps clipped to it; without steps, the span itself. */
  fromS?: number;
  toS?: number;
}

/** Where the phone moved in the whole session (stillness/detect.ts), for the plot and the picker. */
export interface StillnessView {
  startS: number;
  endS: number;
  moving: MovingSpan[];
  longestStill: TimeSpan | null;
  stillFraction: number;
}

export interface LevelSessionResult {
  sessionName: string;
  gravityMps2: number;
  /** Name of the profile used for the compensated columns, or null for raw only. */
  profileName: string | null;
  steps: LevelStepResult[];
  references: Record<string, LevelReference>;
  /** True when the session carries simulator truth (an example session). */
  hasTruth: boolean;
  /** The simulated site's gravity, m/s² (example sessions). */
  truthGravityMps2: number | null;
  stillness: StillnessView;
  /** One sentence per step that contains motion (its angles average over it). */
  motion: CoreText[];
}

export function refKey(label: string, angle: 'roll' | 'pitch'): string {
  return `ref_${label}_${angle}_deg`;
}

/** Step labels `pos1`, `pos2`, … in numeric order (core/leveling/level-run.ts). */
export { positionSteps } from '../core/leveling/level-run.ts';

interface TruthLike extends Partial<CalibrationProfile> {
  scenario?: { name?: string; steps?: { label: string; roll_deg?: number; pitch_deg?: number }[] };
}

export function parseTruth(extra: Record<string, string> | undefined): TruthLike | null {
  if (!extra?.truth) return null;
  try {
    const t = JSON.parse(extra.truth) as TruthLike;
    return t && typeof t === 'object' ? t : null;
  } catch {
    return null;
  }
}

const finiteOrNull = (v: unknown): number | null => {
  const x = typeof v === 'string' && v.trim() !== '' ? Number(v) : typeof v === 'number' ? v : NaN;
  return Number.isFinite(x) ? x : null;
};

/**
 * The reference angles of each position: the student's entry when there is one, else the
 * simulator's truth (per-step angles in the truth when present; for the built-in leveling
 * scenario the n-th pose of LEVELING_POSES is `pos<n>`, scenarios.ts).
 */
export function levelReferences(labels: readonly string[], extra: Record<string, string> | undefined): Record<string, LevelReference> {
  const truth = parseTruth(extra);
  const out: Record<string, LevelReference> = {};
  for (const label of labels) {
    const roll = finiteOrNull(extra?.[refKey(label, 'roll')]);
    const pitch = finiteOrNull(extra?.[refKey(label, 'pitch')]);
    if (roll !== null || pitch !== null) {
      out[label] = { rollDeg: roll, pitchDeg: pitch, source: 'student' };
      continue;
    }
    const t = truthAngles(truth, label);
    if (t) out[label] = { ...t, source: 'simulated truth' };
  }
  return out;
}

function truthAngles(truth: TruthLike | null, label: string): EnteredReference | null {
  if (!truth?.scenario) return null;
  const step = truth.scenario.steps?.find((s) => s.label === label);
  if (step && (Number.isFinite(step.roll_deg) || Number.isFinite(step.pitch_deg))) {
    return { rollDeg: finiteOrNull(step.roll_deg), pitchDeg: finiteOrNull(step.pitch_deg) };
  }
  const k = Number(/^pos(\d+)$/.exec(label)?.[1] ?? NaN);
  const pose = truth.scenario.name === 'leveling' ? LEVELING_POSES[k - 1] : undefined;
  return pose ? { rollDeg: pose.rollDeg, pitchDeg: pose.pitchDeg } : null;
}

/** `extra` with the entered references set (null removes a key). */
export function withReferences(extra: Record<string, string> | undefined, refs: Record<string, EnteredReference>): Record<string, string> {
  const next = { ...(extra ?? {}) };
  for (const [label, r] of Object.entries(refs)) {
    for (const angle of ['roll', 'pitch'] as const) {
      const v = angle === 'roll' ? r.rollDeg : r.pitchDeg;
      if (v === null || !Number.isFinite(v)) delete next[refKey(label, angle)];
      else next[refKey(label, angle)] = String(v);
    }
  }
  return next;
}

function truthProfileOf(rec: Recording): CalibrationProfile {
  const t = parseTruth(rec.meta.extra);
  if (!t?.accel || !t.gyro) throw new DataError({ text: T('noTruthToCompensate') });
  return t as CalibrationProfile;
}

export const levelingApi = {
  /** Roll and pitch of every `pos<n>` step (all labelled steps if there is none), raw and compensated. */
  levelSession(sessionId: string, opts: LevelSessionOptions): Promise<WorkerResult<LevelSessionResult>> {
    return guarded(undefined, async () => {
      const rec = await sessionRecording(sessionId);
      const profile = opts.truthProfile ? truthProfileOf(rec) : await profileById(opts.profileId);
      // The same assembly as the CLI's `level` (core/leveling/level-run.ts): steps, stillness, angles.
      const { steps, stillness: still } = levelRun(rec, { gravityMps2: opts.gravityMps2, profile, fileName: rec.meta.name, fromS: opts.fromS, toS: opts.toS, stillness: recordStillness(rec) });
      const truth = parseTruth(rec.meta.extra);
      return {
        sessionName: rec.meta.name ?? 'session',
        gravityMps2: opts.gravityMps2,
        profileName: profile ? (opts.truthProfile ? 'simulated truth' : (profile.name ?? 'calibration profile')) : null,
        steps,
        references: levelReferences(steps.map((s) => s.label), rec.meta.extra),
        hasTruth: truth !== null,
        truthGravityMps2: typeof truth?.gravity === 'number' ? truth.gravity : null,
        stillness: { startS: still.startS, endS: still.endS, moving: still.moving, longestStill: still.longestStill, stillFraction: still.stillFraction },
        motion: steps
          .filter((st) => st.moving.length)
          .map((st) => STILLNESS_TEXTS('levelStepMovedShort', { step: st.label, moved: movedText(st.moving) })),
      };
    });
  },

  /** Store the student's reference angles with the session (meta.extra, see the module doc). */
  saveLevelReferences(sessionId: string, refs: Record<string, EnteredReference>): Promise<WorkerResult<true>> {
    return guarded(undefined, async () => {
      const db = await labDb();
      const s = await getSession(db, sessionId);
      if (!s) throw new DataError({ text: T('sessionGone') });
      // closeSession is the session-store verb that may patch `meta`; the status is kept as it is.
      await closeSession(db, sessionId, {
        meta: { ...s.meta, extra: withReferences(s.meta.extra, refs) },
        updatedEpochMs: Math.max(Date.now(), s.updatedEpochMs + 1),
        status: s.status,
      });
      return true as const;
    });
  },
};
