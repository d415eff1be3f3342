import type { CalibrationProfile } from '../calibration/profile.ts';
import type { Recording, Step } from '../recording/recording.ts';
import { detectStillness, type StillnessReport } from '../stillness/detect.ts';
import { levelSteps, type LevelStepResult } from './level-steps.ts';

/**
 * Experiment 3 (initial leveling) assembled once, for the app's worker and the CLI alike
 * (issue 16; the CLI used to level every labelled step, the app only the positions): which
 * steps, the stillness check of the whole record, raw and compensated angles per step.
 */
export interface LevelRunRequest {
  gravityMps2: number;
  profile?: CalibrationProfile;
  /** Only [fromS, toS] (recording seconds): steps clipped to it; without steps, the span itself. */
  fromS?: number;
  toS?: number;
  /** For the problems' wording. */
  fileName?: string;
  /** detectStillness(rec), when the caller has it already (the app's worker: stillness-memo.ts). */
  stillness?: StillnessReport;
}

export interface LevelRun {
  steps: LevelStepResult[];
  /** The stillness check of the whole record. */
  stillness: StillnessReport;
}

/** Step labels `pos1`, `pos2`, … in numeric order: the leveling screen's positions. */
export function positionSteps(steps: readonly Step[]): Step[] {
  const num = (s: Step) => Number(/^pos(\d+)$/.exec(s.label)?.[1] ?? NaN);
  return steps.filter((s) => Number.isFinite(num(s))).sort((a, b) => num(a) - num(b));
}

/**
 * Roll and pitch of every `pos<n>` step (of every labelled step when there is none, of the whole
 * record, or [fromS, toS], without steps), raw and with the profile (level-steps.ts).
 */
export function levelRun(rec: Recording, req: LevelRunRequest): LevelRun {
  const pos = positionSteps(rec.steps);
  const view: Recording = pos.length ? { ...rec, steps: pos } : rec;
  const stillness = req.stillness ?? detectStillness(rec);
  const steps = levelSteps(view, { gravityMps2: req.gravityMps2, profile: req.profile, fileName: req.fileName, fromS: req.fromS, toS: req.toS, stillness });
  return { steps, stillness };
}
