import { DataError } from '../core/errors.ts';
import type { ImportJobMessage } from './import-job.ts';
import type { ParsedImport } from './import-read.ts';
import { withEntryPaths, type ImportRequest } from './import-request.ts';
import { CancelledError, checkCancelled, isCancelled, yieldToEvents } from './jobs.ts';
import type { ProgressFn } from './result.ts';
import { WORKER_TEXTS as T } from './texts.ts';

/** How often the idle main worker looks for a cancel of a running import job, ms. */
const CANCEL_POLL_MS = 50;

/**
 * Import step 1 in a one-shot nested worker (import-job.ts) when the platform has them: a cancel
 * terminates it at once, however long a slice takes, and the main worker answers every other
 * call meanwhile; the next import starts a fresh job. Nothing is stored by this step, so a
 * cancelled or failed import leaves nothing behind. Without Worker (tests, old engines) it runs
 * here and a cancel is seen between slices.
 */
export function parseImport(req: ImportRequest, jobId: number, onProgress: ProgressFn): Promise<ParsedImport> {
  if (typeof Worker !== 'function') {
    // on demand (in-thread-import.ts): the readers are in the job worker's bundle already
    return import('./in-thread-import.ts').then((m) => m.readImport(req, (f) => onProgress(f, 'reading'), async () => {
      checkCancelled(jobId);
      await yieldToEvents(); // a cancel pressed during this slice arrives here
      checkCancelled(jobId);
    }));
  }
  const job = new Worker(new URL('./import-job.ts', import.meta.url), { type: 'module' });
  return new Promise<ParsedImport>((resolve, reject) => {
    const finish = () => {
      clearInterval(poll);
      job.terminate();
    };
    // The cancel message reaches this (idle) worker; poll for it and stop the job.
    const poll = setInterval(() => {
      if (isCancelled(jobId)) {
        finish();
        reject(new CancelledError());
      }
    }, CANCEL_POLL_MS);
    job.onmessage = (e: MessageEvent<ImportJobMessage>) => {
      const m = e.data;
      if (m.type === 'progress') return onProgress(m.fraction, 'reading');
      finish();
      if (m.type === 'error') reject(m.problem ? new DataError(m.problem) : new Error(m.message));
      else resolve(m.parsed);
    };
    job.onerror = (e) => {
      finish();
      reject(new DataError({ text: T('importStopped', { why: e.message || T('workerError') }) }));
    };
    job.postMessage(withEntryPaths(req)); // the paths, which the nested worker's Files no longer carry
  });
}
