import { prepareSpan, type PreparedSpan, type SpanChoice } from '../core/allan/span.ts';
import type { Recording } from '../core/recording/recording.ts';

/**
 * The Allan span of a session and the timing of its stamps (core/allan/span.ts prepareSpan), the
 * last one asked for kept per recording object (the worker's cached recording, as in
 * stillness-memo.ts): the span proposal makes it, the Run that follows hands it to the job, which
 * then does not work it out again (8 h at 100 Hz: ~80 ms of the job, Chromium on the 2-core VM,
 * issue 18). Another From/To makes a new one.
 */
const spans = new WeakMap<Recording, PreparedSpan>();

export function recordSpan(rec: Recording, fromS?: number, toS?: number, span?: SpanChoice): PreparedSpan {
  const kept = spans.get(rec);
  if (kept && kept.fromS === fromS && kept.toS === toS) return kept;
  const made = prepareSpan(rec, fromS, toS, span);
  spans.set(rec, made);
  return made;
}

/** recordSpan after the current message has been answered (the proposal has its span already). */
export function prepareSpanLater(rec: Recording, fromS: number | undefined, toS: number | undefined, span: SpanChoice): void {
  setTimeout(() => recordSpan(rec, fromS, toS, span), 0);
}
