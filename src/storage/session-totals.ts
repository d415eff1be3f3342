import type { NewSession } from './session-store.ts';
import { chunkBytes } from './chunks.ts';
import type { ChunkRecord, SessionRecord } from './schema.ts';

/** Helpers shared by the session verbs (session-store.ts) and the import's save (import-save.ts). */

export function newSessionId(): string {
  return crypto.randomUUID();
}

export function emptySession(id: string, init: NewSession, status: SessionRecord['status']): SessionRecord {
  return {
    id,
    name: init.name,
    kind: init.kind,
    status,
    createdEpochMs: init.createdEpochMs,
    updatedEpochMs: init.createdEpochMs,
    meta: init.meta,
    steps: init.steps ?? [],
    gaps: init.gaps ?? [],
    sampleCount: 0,
    firstTimeS: NaN,
    lastTimeS: NaN,
    chunkCount: 0,
    bytes: 0,
  };
}

export function addChunkTotals(s: SessionRecord, c: ChunkRecord): void {
  const n = c.dtS.length;
  if (n === 0) return;
  if (s.sampleCount === 0) s.firstTimeS = c.t0S;
  s.lastTimeS = c.t0S + c.dtS[n - 1];
  s.sampleCount += n;
  s.chunkCount = Math.max(s.chunkCount, c.seq + 1);
  s.bytes += chunkBytes(c);
}

/** Abort a transaction whose failure the caller reports itself (no unhandled `done` rejection). */
export function abandon(tx: { abort(): void; done: Promise<void> }): void {
  tx.done.catch(() => undefined);
  tx.abort();
}
