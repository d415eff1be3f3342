import 'fake-indexeddb/auto';
import { afterEach, describe, expect, it } from 'vitest';
import { chunkRecording } from '../../src/storage/chunks.ts';
import { openLabDb, type LabDatabase } from '../../src/storage/db.ts';
import { writeChunkSegment, type ChunkSegment } from '../../src/storage/import-save.ts';
import type { Recording } from '../../src/core/recording/recording.ts';
import type { ImportSaveJobMessage } from '../../src/worker/import-save-job.ts';
import { segmentWriter } from '../../src/worker/import-save-runner.ts';

/**
 * The import save's job workers (import-save-runner.ts) as the browser can treat them: a job
 * that answers, one that says it is alive for longer than the silence limit, one that fails its
 * write, and one stopped without any event (a worker killed for memory fires no error event):
 * before the watchdog that save waited forever. Stand-in workers write through the same
 * writeChunkSegment the real job calls.
 */
const g = globalThis as Record<string, unknown>;
type Behaviour = 'writes' | 'slow' | 'fails' | 'dies';

class FakeSaveJob {
  static behaviour: Behaviour = 'writes';
  static db: LabDatabase;
  static made: FakeSaveJob[] = [];
  onmessage: ((e: { data: ImportSaveJobMessage }) => void) | null = null;
  onerror: ((e: { message: string; preventDefault(): void }) => void) | null = null;
  terminated = false;
  /** It wrote the segment and said so before it was ended. */
  answered = false;
  private timers: ReturnType<typeof setInterval>[] = [];
  constructor() {
    FakeSaveJob.made.push(this);
  }
  postMessage(seg: ChunkSegment) {
    const send = (m: ImportSaveJobMessage) => {
      if (this.terminated) return;
      if (m.type === 'done') this.answered = true;
      this.onmessage?.({ data: m });
    };
    const b = FakeSaveJob.behaviour;
    if (b === 'dies') return; // gone, without a word
    if (b === 'fails') return void setTimeout(() => send({ type: 'error', name: 'QuotaExceededError', message: 'full' }), 5);
    if (b === 'slow') {
      // alive every 10 ms for 200 ms: four times the test's 50 ms silence limit, then the write
      this.timers.push(setInterval(() => send({ type: 'alive' }), 10));
      this.timers.push(setTimeout(() => void writeChunkSegment(FakeSaveJob.db, seg).then(() => send({ type: 'done' })), 200));
      return;
    }
    void writeChunkSegment(FakeSaveJob.db, seg).then(() => send({ type: 'done' }));
  }
  terminate() {
    this.terminated = true;
    for (const t of this.timers) clearInterval(t);
  }
}

afterEach(() => {
  delete g.Worker;
  FakeSaveJob.made = [];
});

let dbCount = 0;

/** 12 s at 50 Hz: 12 one-second chunks, one segment. */
function segmentOf(sessionId: string): { seg: ChunkSegment; rec: Recording } {
  const n = 600;
  const timeS = Float64Array.from({ length: n }, (_, i) => i / 50);
  const ch = Array.from({ length: 6 }, (_, c) => Float32Array.from({ length: n }, (_, i) => Math.sin(i / 7 + c)));
  const rec: Recording = { timeS, accMps2: [ch[0], ch[1], ch[2]], gyroDps: [ch[3], ch[4], ch[5]], steps: [], gaps: [], meta: { sourceFormat: 'simulated' } };
  return { seg: { sessionId, seq0: 0, timeS, channels: ch, start: 0, end: n, perTx: 5 }, rec };
}

async function run(behaviour: Behaviour) {
  g.Worker = FakeSaveJob;
  FakeSaveJob.behaviour = behaviour;
  const db = (FakeSaveJob.db = await openLabDb(`save-runner-${dbCount++}`));
  const { seg, rec } = segmentOf('s1');
  const outcome = await segmentWriter(db, 50)(seg).then(() => 'saved', (e: Error) => e.name);
  const chunks = await db.getAll('chunks', IDBKeyRange.bound(['s1', 0], ['s1', Infinity]));
  return { outcome, chunks, expected: chunkRecording('s1', rec), job: FakeSaveJob.made[0] };
}

describe('the import save job, whatever becomes of it', () => {
  it('a job that writes: saved by it, and ended', async () => {
    const r = await run('writes');
    expect(r.outcome).toBe('saved');
    expect(r.chunks).toEqual(r.expected);
    expect(r.job.answered).toBe(true);
    expect(r.job.terminated).toBe(true);
  });

  it('a job stopped without any event: after the silence limit the segment is written here, all of it', async () => {
    const r = await run('dies');
    expect(r.job.answered).toBe(false);
    expect(r.outcome).toBe('saved');
    expect(r.chunks).toEqual(r.expected);
    expect(r.job.terminated).toBe(true);
  });

  it('a slow job that keeps saying it is alive is not taken for dead: it saves, nothing is written twice', async () => {
    const r = await run('slow');
    expect(r.outcome).toBe('saved');
    expect(r.chunks).toEqual(r.expected);
    expect(r.job.answered).toBe(true); // by the job, not by the fallback here after a false alarm
  });

  it("a job whose write fails: the error keeps its name (a full disk), and it is not written again here", async () => {
    const r = await run('fails');
    expect(r.outcome).toBe('QuotaExceededError');
    expect(r.chunks).toEqual([]);
    expect(r.job.terminated).toBe(true);
  });
});
