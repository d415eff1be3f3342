import type { CoreText } from '../text.ts';
import { MIN_STILL_S, type MovingSpan, type TimeSpan } from './detect.ts';
import { STILLNESS_TEXTS as T } from './texts.ts';

/** At most this many spans are named in one sentence; the rest are counted. */
export const SPANS_NAMED = 3;

const seconds = (s: number) => s.toFixed(1);
/** Rates of a handled phone are tens to hundreds of °/s: whole degrees; slow tilts get one decimal. */
const rate = (dps: number) => (dps >= 10 ? dps.toFixed(0) : dps.toFixed(1));

export function spanText(s: MovingSpan): CoreText {
  return T('span', { start: seconds(s.startS), end: seconds(s.endS), peak: rate(s.peakGyroDps) });
}

/**
 * "the phone moved between 3.2 s and 9.8 s (up to 240 °/s)", or for several spans
 * "the phone moved 4 times: between …, between …, between … and 1 more time(s)".
 * Times are seconds of the recording (the plots' time axis). Needs at least one span.
 */
export function movedText(spans: readonly MovingSpan[]): CoreText {
  if (spans.length === 0) throw new Error('movedText: no moving span');
  if (spans.length === 1) return T('movedOnce', { where: spanText(spans[0]) });
  const shown = spans.slice(0, SPANS_NAMED).map(spanText);
  let list = shown[shown.length - 1];
  for (let i = shown.length - 2; i >= 0; i--) list = T('spans', { first: shown[i], rest: list });
  const where = spans.length > SPANS_NAMED ? T('movedMore', { shown: list, more: spans.length - SPANS_NAMED }) : list;
  return T('movedMany', { n: spans.length, where });
}

/** "the longest still span is 17.6 s to 37.2 s" (rounded inwards), or that there is none. */
export function longestStillText(span: TimeSpan | null): CoreText {
  if (!span) return T('noStill', { min: MIN_STILL_S });
  return T('longestStill', { start: (Math.ceil(span.startS * 10) / 10).toFixed(1), end: (Math.floor(span.endS * 10) / 10).toFixed(1) });
}
