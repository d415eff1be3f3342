import type { Recording, Step } from '../recording/recording.ts';
import type { CoreText } from '../text.ts';
import { detectStillness, movingWithin, type StillnessReport } from './detect.ts';
import { movedText } from './describe.ts';
import { STILLNESS_TEXTS as T } from './texts.ts';

/**
 * The stillness checks of the experiments that only warn (docs/stillness.md): the Allan test
 * (one note when the analysed span contains motion) and the static poses of the six-position
 * calibration (one warning per pose that contains motion; the turns are meant to move).
 */
export function allanMotionNotes(rec: Recording, startS: number, endS: number, report: StillnessReport = detectStillness(rec)): CoreText[] {
  const moving = movingWithin(report, startS, endS);
  return moving.length ? [T('allanMoved', { moved: movedText(moving) })] : [];
}

export function poseMotionWarnings(rec: Recording, poses: readonly Step[], report: StillnessReport = detectStillness(rec)): CoreText[] {
  return poses.flatMap((p) => {
    const moving = movingWithin(report, p.startS, p.endS);
    return moving.length ? [T('poseMoved', { pose: p.label, moved: movedText(moving) })] : [];
  });
}
