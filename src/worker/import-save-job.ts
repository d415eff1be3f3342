import { labDb } from '../storage/db.ts';
import { writeChunkSegment, type ChunkSegment } from '../storage/import-save.ts';
import { SAVE_JOB_ALIVE_EVERY_MS } from './import-save-runner.ts';

/**
 * A one-shot worker that writes one segment of an import's chunks (storage/import-save.ts),
 * started and ended by import-save-runner.ts: what Chromium keeps of each put until a major GC
 * goes with the worker (issue 18), instead of piling up in the main worker over an 8-h save.
 */
export type ImportSaveJobMessage = { type: 'alive' } | { type: 'done' } | { type: 'error'; name: string; message: string };

const scope = self as unknown as { postMessage(m: ImportSaveJobMessage): void };

self.onmessage = async (e: MessageEvent<ChunkSegment>) => {
  // the runner counts a silent job as dead (a worker stopped for memory fires no error event)
  const alive = setInterval(() => scope.postMessage({ type: 'alive' }), SAVE_JOB_ALIVE_EVERY_MS);
  try {
    await writeChunkSegment(await labDb(), e.data);
    clearInterval(alive);
    scope.postMessage({ type: 'done' });
  } catch (err) {
    clearInterval(alive);
    // a DOMException's name (QuotaExceededError) is what the main worker explains (storage/errors.ts)
    const { name, message } = err instanceof Error || err instanceof DOMException ? err : { name: 'Error', message: String(err) };
    scope.postMessage({ type: 'error', name, message });
  }
};
