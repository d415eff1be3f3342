import { minMaxEnvelope, type Envelope } from '../core/recording/decimate.ts';
import { channelColumns } from '../core/recording/recording.ts';
import type { StillnessReport } from '../core/stillness/detect.ts';
import type { StillnessView } from './api-leveling.ts';
import { sessionRecording } from './api-sessions.ts';
import { guarded, type WorkerResult } from './result.ts';
import { recordStillness } from './stillness-memo.ts';

/** A session's plot envelope and where the phone moved in it (the still-span picker's plot). */
export interface SessionStillness {
  /** The six channels (acc x y z, gyro x y z), min/max-decimated to `buckets` bins. */
  envelope: Envelope;
  stillness: StillnessView;
}

/** What the screens need of a stillness report (docs/stillness.md). */
export function stillnessView(r: StillnessReport): StillnessView {
  return { startS: r.startS, endS: r.endS, moving: r.moving, longestStill: r.longestStill, stillFraction: r.stillFraction };
}

/** Stillness of a stored session (src/core/stillness), read once with its plot envelope. */
export const stillnessApi = {
  sessionStillness(sessionId: string, buckets: number): Promise<WorkerResult<SessionStillness>> {
    return guarded(undefined, async () => {
      const rec = await sessionRecording(sessionId);
      return { envelope: minMaxEnvelope(rec.timeS, channelColumns(rec), buckets), stillness: stillnessView(recordStillness(rec)) };
    });
  },
};
