import type { Recording, Step, Gap } from '../core/recording/recording.ts';
import { unpackChunks, unpackStream } from './chunks.ts';
import type { LabDatabase } from './db.ts';
import type { ChunkRecord, ExperimentKind, SessionRecord } from './schema.ts';
import { SessionGoneError, SessionRecordingError, storageProblem } from './errors.ts';
import { overviewKeys } from './overview-store.ts';
import { abandon, addChunkTotals, emptySession, newSessionId } from './session-totals.ts';

export { newSessionId } from './session-totals.ts';
export { saveRecordingAsSession, IMPORT_CHUNKS_PER_TX } from './import-save.ts';

/**
 * Session verbs over IndexedDB. Chunks are appended with relaxed durability, each in one
 * transaction together with the session's running totals, so whatever was committed before a
 * crash is consistent; closing a session is a strict write (docs/platform.md, IndexedDB).
 */
export interface NewSession {
  name: string;
  kind: ExperimentKind;
  meta: Recording['meta'];
  createdEpochMs: number;
  steps?: Step[];
  gaps?: Gap[];
}

export async function createSession(db: LabDatabase, init: NewSession): Promise<SessionRecord> {
  const s = emptySession(newSessionId(), init, 'recording');
  await db.put('sessions', s);
  return s;
}

/**
 * Append one chunk (and the session's current steps/gaps) atomically. Throws the transaction's
 * error — QuotaExceededError at the commit, or SessionGoneError when the session was deleted (in
 * another tab) — so the recorder can stop cleanly and say which; earlier chunks stay.
 */
export async function appendChunk(
  db: LabDatabase,
  chunk: ChunkRecord,
  patch: { steps?: Step[]; gaps?: Gap[]; updatedEpochMs: number },
): Promise<SessionRecord> {
  const tx = db.transaction(['sessions', 'chunks'], 'readwrite', { durability: 'relaxed' });
  const sessions = tx.objectStore('sessions');
  const s = await sessions.get(chunk.sessionId);
  if (!s) {
    abandon(tx);
    throw new SessionGoneError(chunk.sessionId);
  }
  addChunkTotals(s, chunk);
  if (patch.steps) s.steps = patch.steps;
  if (patch.gaps) s.gaps = patch.gaps;
  s.updatedEpochMs = patch.updatedEpochMs;
  await Promise.all([tx.objectStore('chunks').put(chunk), sessions.put(s), tx.done]);
  return s;
}

/**
 * Append several chunks of one session in one transaction (relaxed durability), with the
 * session's running totals: a generated session (an example) is written a minute at a time.
 */
export async function appendChunks(db: LabDatabase, sessionId: string, chunks: ChunkRecord[], updatedEpochMs: number): Promise<SessionRecord> {
  const tx = db.transaction(['sessions', 'chunks'], 'readwrite', { durability: 'relaxed' });
  const sessions = tx.objectStore('sessions');
  const s = await sessions.get(sessionId);
  if (!s) {
    abandon(tx);
    throw new SessionGoneError(sessionId);
  }
  const store = tx.objectStore('chunks');
  const writes: Promise<unknown>[] = [];
  for (const c of chunks) {
    addChunkTotals(s, c);
    writes.push(store.put(c));
  }
  s.updatedEpochMs = updatedEpochMs;
  await Promise.all([...writes, sessions.put(s), tx.done]);
  return s;
}

/** Final strict write when recording stops. */
export async function closeSession(
  db: LabDatabase,
  id: string,
  patch: Partial<Pick<SessionRecord, 'steps' | 'gaps' | 'sampleRateHz' | 'quantization' | 'meta'>> & {
    updatedEpochMs: number;
    status?: SessionRecord['status'];
  },
): Promise<SessionRecord> {
  const tx = db.transaction('sessions', 'readwrite', { durability: 'strict' });
  const s = await tx.store.get(id);
  if (!s) {
    abandon(tx);
    throw new SessionGoneError(id);
  }
  const next: SessionRecord = { ...s, ...patch, status: patch.status ?? 'complete' };
  await Promise.all([tx.store.put(next), tx.done]);
  return next;
}

/** The stored sessions, newest first; an import still being saved (status 'importing') is not one yet. */
export async function listSessions(db: LabDatabase): Promise<SessionRecord[]> {
  const all = await db.getAllFromIndex('sessions', 'by-created');
  return all.filter((s) => s.status !== 'importing').reverse();
}

export function getSession(db: LabDatabase, id: string): Promise<SessionRecord | undefined> {
  return db.get('sessions', id);
}

export async function updateSession(
  db: LabDatabase,
  id: string,
  patch: Partial<Pick<SessionRecord, 'name' | 'kind' | 'linkedCalibrationId' | 'steps'>> & { notes?: string },
): Promise<SessionRecord> {
  const tx = db.transaction('sessions', 'readwrite');
  const s = await tx.store.get(id);
  if (!s) throw new Error(`updateSession: no session ${id}`);
  const { notes, ...rest } = patch;
  // a new updatedEpochMs: readers that cache a session's recording by it (the worker) see the new name and notes
  const next: SessionRecord = { ...s, ...rest, meta: notes === undefined ? s.meta : { ...s.meta, notes }, updatedEpochMs: Math.max(Date.now(), s.updatedEpochMs + 1) };
  if (patch.name !== undefined) next.meta = { ...next.meta, name: patch.name };
  await Promise.all([tx.store.put(next), tx.done]);
  return next;
}

/**
 * Delete a session with its samples. A session whose status is 'recording' is refused
 * (SessionRecordingError) unless `evenIfRecording`: the caller has checked that no live page
 * records it (session-locks.ts), or it is the caller's own unfinished one. The check and the
 * delete are one transaction, so a recorder in another tab cannot lose its session between them.
 * Deletes need no quota: this works on a full disk.
 */
export async function deleteSession(db: LabDatabase, id: string, opts: { evenIfRecording?: boolean } = {}): Promise<void> {
  const tx = db.transaction(['sessions', 'chunks', 'streams', 'overviews'], 'readwrite');
  const s = await tx.objectStore('sessions').get(id);
  if (s?.status === 'recording' && !opts.evenIfRecording) {
    abandon(tx);
    throw new SessionRecordingError(id);
  }
  await Promise.all([
    tx.objectStore('chunks').delete(IDBKeyRange.bound([id, 0], [id, Infinity])),
    tx.objectStore('streams').delete(IDBKeyRange.bound([id, '', 0], [id, '\uffff', Infinity])),
    tx.objectStore('overviews').delete(overviewKeys(id)),
    tx.objectStore('sessions').delete(id),
    tx.done,
  ]);
}

/** All chunks of a session in order (for analysis and export). */
export function readChunks(db: LabDatabase, id: string): Promise<ChunkRecord[]> {
  return db.getAll('chunks', IDBKeyRange.bound([id, 0], [id, Infinity]));
}

/** The session as a Recording (Float32 channel columns, Float64 time). */
export async function readRecording(db: LabDatabase, id: string): Promise<Recording> {
  const s = await getSession(db, id);
  if (!s) throw new Error(`readRecording: no session ${id}`);
  const { timeS, acc, gyro } = unpackChunks(await readChunks(db, id));
  const rec: Recording = { timeS, accMps2: acc, gyroDps: gyro, steps: s.steps, gaps: s.gaps, meta: { ...s.meta, name: s.name } };
  if (s.meta.extra?.native_streams) {
    const stream = async (sensor: 'acc' | 'gyro') =>
      unpackStream(await db.getAll('streams', IDBKeyRange.bound([id, sensor, 0], [id, sensor, Infinity])));
    const [accOwn, gyroOwn] = await Promise.all([stream('acc'), stream('gyro')]);
    if (accOwn.timeS.length && gyroOwn.timeS.length) rec.native = { acc: accOwn, gyro: gyroOwn };
  }
  return rec;
}

/**
 * Sessions left in 'recording' by a reload, crash or killed tab: keep what was flushed, mark
 * them 'interrupted' and note the gap at their end. `stillRecording` says which ids a live page
 * still owns (Web Locks), so a second tab does not steal them. A session whose mark cannot be
 * written (a full disk) stays as it is, in `notClosed`, and is tried again at the next start:
 * its samples are all there, and it can still be exported or deleted. An import whose save was
 * cut off (status 'importing', its lock not held by a live page) is deleted with what it wrote:
 * it was never shown, and the file is still there to import again. Never throws for one
 * session's write; the boot goes on.
 */
export async function recoverInterrupted(
  db: LabDatabase,
  stillRecording: (id: string) => boolean,
  nowEpochMs: number,
): Promise<{ recovered: SessionRecord[]; notClosed: { id: string; full: boolean }[]; discardedImports: string[] }> {
  const recovered: SessionRecord[] = [];
  const notClosed: { id: string; full: boolean }[] = [];
  const discardedImports: string[] = [];
  for (const s of await db.getAll('sessions')) {
    if (s.status === 'importing' && !stillRecording(s.id)) {
      // deletes need no quota; one that fails anyway is tried again at the next start
      await deleteSession(db, s.id).then(() => discardedImports.push(s.id), () => undefined);
      continue;
    }
    if (s.status !== 'recording' || stillRecording(s.id)) continue;
    const gaps: Gap[] = Number.isFinite(s.lastTimeS)
      ? [...s.gaps, { startS: s.lastTimeS, endS: s.lastTimeS, reason: 'interrupted' }]
      : s.gaps;
    try {
      recovered.push(await closeSession(db, s.id, { status: 'interrupted', gaps, updatedEpochMs: nowEpochMs }));
    } catch (e) {
      notClosed.push({ id: s.id, full: storageProblem(e) === 'full' });
    }
  }
  return { recovered, notClosed, discardedImports };
}

/**
 * Open an interrupted session for recording again (the calibration wizard continues after a
 * reload): status back to 'recording', and the interruption becomes a gap from the last stored
 * sample to `resumeAtS`, the session time now by the wall clock since the session was created
 * (sensor clocks restart with the page, so the wall clock is the only link). Samples from the new
 * recording are stored from `resumeAtS` on; nothing is bridged.
 */
export async function reopenSession(db: LabDatabase, id: string, nowEpochMs: number): Promise<{ session: SessionRecord; resumeAtS: number }> {
  const tx = db.transaction('sessions', 'readwrite', { durability: 'strict' });
  const s = await tx.store.get(id);
  if (!s) throw new Error(`reopenSession: no session ${id}`);
  if (s.status !== 'interrupted') throw new Error(`reopenSession: session ${id} is ${s.status}, not interrupted`);
  const lastS = Number.isFinite(s.lastTimeS) ? s.lastTimeS : 0;
  // at least one typical sample interval after the last sample, so time strictly increases
  const resumeAtS = Math.max(lastS + 0.1, (nowEpochMs - s.createdEpochMs) / 1000);
  // recoverInterrupted marked the end with a zero-length gap: it now has its real length
  const gaps = s.gaps.filter((g) => !(g.reason === 'interrupted' && g.startS === lastS && g.endS === lastS));
  gaps.push({ startS: lastS, endS: resumeAtS, reason: 'interrupted' });
  const next: SessionRecord = { ...s, status: 'recording', gaps, updatedEpochMs: nowEpochMs };
  await Promise.all([tx.store.put(next), tx.done]);
  return { session: next, resumeAtS };
}
