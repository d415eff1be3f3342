import type { Alignment } from './alignment.ts';
import type { DriftOptions } from './drift.ts';
import type { InsRunInfo } from './mechanization.ts';
import type { CoreText } from '../text.ts';
import { INS_TEXTS as T } from './texts.ts';
import type { MovingSpan } from '../stillness/detect.ts';
import { movedText } from '../stillness/describe.ts';
import { STILLNESS_TEXTS as ST } from '../stillness/texts.ts';

/**
 * Typical sampling interval, s: the median of up to ~20 000 intervals taken evenly across the
 * record. A full median would sort 2.9 M values for an 8-hour file (~0.2 s); a strided sample
 * is plenty for a gap threshold.
 */
export function typicalDtS(timeS: Float64Array): number {
  const n = timeS.length - 1;
  if (n < 1) return NaN;
  const stride = Math.max(1, Math.floor(n / 20000));
  const dts: number[] = [];
  for (let i = 1; i <= n; i += stride) dts.push(timeS[i] - timeS[i - 1]);
  dts.sort((a, b) => a - b);
  const m = dts.length;
  return m % 2 ? dts[(m - 1) >> 1] : 0.5 * (dts[m / 2 - 1] + dts[m / 2]);
}

interface NoteInputs {
  options: DriftOptions;
  align: Alignment;
  /** Integrated span and full record span, s. */
  lastT: number;
  span: number;
  info: InsRunInfo;
  /** Table times that got no row (past the end of the integrated data). */
  missingTimesS: number[];
  stopped: { message: CoreText } | null;
  /** Where the phone moved inside the integrated span. */
  moving: readonly MovingSpan[];
}

/** Sentences for the student and the report: what was assumed, what was not computed, and why. */
export function driftNotes(x: NoteInputs): CoreText[] {
  const { options, align, lastT, span, info } = x;
  const notes: CoreText[] = [];
  // A phone that moved: said first and instead of "the truth is zero motion", which is then false.
  if (x.moving.length) notes.push(ST('driftMoved', { moved: movedText(x.moving) }));
  if (align.source === 'entered') {
    notes.push(T('noteEntered'));
  } else {
    notes.push(T('noteLeveled', { spanS: String(align.spanS?.toFixed(2)), samples: String(align.samples) }));
    notes.push(T('noteLevelingHidesBias'));
    if (options.headingDeg === undefined) notes.push(T('noteHeadingAssumed'));
  }
  notes.push(options.profile ? T('noteCompensated', { name: options.profile.name ?? T('theCalibrationProfile') }) : T('noteRaw'));
  if (!x.moving.length) notes.push(T('noteTruthZero'));
  if (x.stopped) notes.push(T('noteStoppedCovers', { stopped: x.stopped.message, last: lastT.toFixed(3), span: span.toFixed(3) }));
  if (info.irregularIntervals > 0) notes.push(T('noteIrregular', { n: info.irregularIntervals }));
  const missing = x.missingTimesS;
  if (missing.length) notes.push(T('noteMissingTimes', { times: missing.join(', '), last: lastT.toFixed(3) }));
  if (options.holdHeight) notes.push(T('noteHeightHeld'));
  if (lastT > 600) {
    notes.push(T('noteSchuler'));
    if (!options.holdHeight) notes.push(T('noteVerticalUnstable'));
  }
  return notes;
}
