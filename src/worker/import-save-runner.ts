import { ownSegment, writeChunkSegment, type ChunkSegment, type SegmentWriter } from '../storage/import-save.ts';
import type { LabDatabase } from '../storage/db.ts';
import type { ImportSaveJobMessage } from './import-save-job.ts';

/** How often a save job says it is alive while its segment is written (import-save-job.ts). */
export const SAVE_JOB_ALIVE_EVERY_MS = 1000;

/**
 * How long a save job may stay silent before it counts as dead: a worker the browser stops (out
 * of memory, a crash) fires no error event, and without this the save would wait forever. A job
 * only loading or waiting on its transaction still answers its timer, so only a dead one is this
 * quiet; 15 s covers a slow phone loading the job's script.
 */
export const SAVE_JOB_SILENCE_MS = 15_000;

/**
 * The import save's segment writer (storage/import-save.ts saveRecordingAsSession): each segment
 * written by a one-shot worker (import-save-job.ts) that ends after it, so the memory Chromium
 * keeps per put goes with it (issue 18). The segment's samples are copied out (10 min at 100 Hz:
 * 1.9 MB) and moved to the job, not the whole recording: the parsed import stays here, intact,
 * whatever happens to the job. Without Worker (Vitest, Safari 15.0–15.4), when a job cannot
 * start, or when it goes silent (SAVE_JOB_SILENCE_MS), the segment is written here: puts by key,
 * so writing a segment again is harmless.
 */
export function segmentWriter(db: LabDatabase, silenceMs = SAVE_JOB_SILENCE_MS): SegmentWriter {
  if (typeof Worker !== 'function') return (seg) => writeChunkSegment(db, seg);
  return (seg) => writeInJob(seg, silenceMs).catch((e: unknown) => {
    if (e instanceof JobFailed) return writeChunkSegment(db, seg);
    throw e;
  });
}

/** The job itself failed (did not load, threw outside its handler, went silent): not the write's own error. */
class JobFailed extends Error {}

function writeInJob(seg: ChunkSegment, silenceMs: number): Promise<void> {
  const own = ownSegment(seg);
  const job = new Worker(new URL('./import-save-job.ts', import.meta.url), { type: 'module' });
  return new Promise<void>((resolve, reject) => {
    let watchdog: ReturnType<typeof setTimeout> | undefined;
    const end = () => {
      clearTimeout(watchdog);
      job.terminate();
    };
    const watch = () => {
      clearTimeout(watchdog);
      watchdog = setTimeout(() => {
        end();
        reject(new JobFailed(`the save job said nothing for ${silenceMs / 1000} s`));
      }, silenceMs);
    };
    watch();
    job.onmessage = (e: MessageEvent<ImportSaveJobMessage>) => {
      const m = e.data;
      if (m.type === 'alive') return watch();
      end();
      if (m.type === 'done') resolve();
      else reject(Object.assign(new Error(m.message), { name: m.name }));
    };
    job.onerror = (e) => {
      e.preventDefault();
      end();
      reject(new JobFailed(e.message));
    };
    job.postMessage(own, [own.timeS.buffer, ...own.channels.map((c) => c.buffer)]); // moved, not copied again
  });
}
