import { AllanCancelled, analyzeAllan, type AllanOptions, type AllanResult } from '../core/allan/analyze.ts';
import type { Recording } from '../core/recording/recording.ts';
import { CancelledError } from './jobs.ts';

/**
 * The Allan analysis run in the main worker itself, where nested workers are missing (Vitest;
 * Safari 15.0–15.4). Loaded by api-allan.ts with import() on that path only, so the analysis
 * code is not in the main worker's bundle twice (the job worker, allan-job.ts, has its own), and
 * its chunk (in-thread-*.js) is left out of the precache (vite.config.ts, issue 18).
 */
export function analyzeInThread(rec: Recording, options: AllanOptions, onProgress: (f: number) => void, isCancelled: () => boolean): AllanResult {
  try {
    return analyzeAllan(rec, options, onProgress, isCancelled);
  } catch (e) {
    throw e instanceof AllanCancelled ? new CancelledError() : e;
  }
}
