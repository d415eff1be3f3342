import type { Recording } from '../core/recording/recording.ts';
import { detectStillness, type StillnessReport } from '../core/stillness/detect.ts';

/**
 * detectStillness(rec) once per recording object. The worker keeps the recording it read last
 * (api-sessions.ts sessionRecording: the same object until the session changes), so the still-span
 * picker, the leveling, the drift test and every Allan run of a session share one report: a full
 * pass over the six channels each, ~0.1–0.25 s for 8 h at 100 Hz on the 2-core VM (issue 18).
 * A recording read again (the session changed) is a new object, so its report is computed anew;
 * a dropped recording takes its report with it (WeakMap).
 */
const reports = new WeakMap<Recording, StillnessReport>();

export function recordStillness(rec: Recording): StillnessReport {
  let report = reports.get(rec);
  if (!report) {
    report = detectStillness(rec);
    reports.set(rec, report);
  }
  return report;
}

/**
 * recordStillness(rec) after the current message has been answered (a task of its own), so that
 * a screen that will need it (the Allan screen's span proposal) has it ready by the time the
 * student taps Run. A message arriving meanwhile waits for it at most once, and then finds it done.
 */
export function prepareStillness(rec: Recording): void {
  if (reports.has(rec)) return;
  setTimeout(() => recordStillness(rec), 0);
}
