import 'fake-indexeddb/auto';
import { afterEach, describe, expect, it } from 'vitest';
import { analyzeAllan, type AllanOptions } from '../../src/core/allan/analyze.ts';
import type { Recording } from '../../src/core/recording/recording.ts';
import { labDb } from '../../src/storage/db.ts';
import { listSessions, saveRecordingAsSession } from '../../src/storage/session-store.ts';
import type { AllanJobMessage } from '../../src/worker/allan-job.ts';
import { api } from '../../src/worker/api.ts';
import { syntheticRecording } from '../core/allan/synthetic-imu.ts';

/**
 * Cancel in the middle of a long Allan analysis (issue 16: a no-op `cancel` left every test green).
 * Both paths of api-allan.ts: nested one-shot workers stopped by terminate(), and the in-thread
 * kernel stopped by its isCancelled poll. The cancel goes through the merged api's `cancel`, as
 * the UI sends it.
 */
const g = globalThis as Record<string, unknown>;

/**
 * A stand-in for allan-job.ts as a nested Worker: it computes the real result, then hands its
 * messages over one every 40 ms (analyzeAllan reports once per axis: ~0.3 s in all), as a worker
 * busy for a while would; terminate() stops delivery.
 */
class SlowAllanWorker {
  static made: SlowAllanWorker[] = [];
  onmessage: ((e: { data: AllanJobMessage }) => void) | null = null;
  onerror: ((e: { message: string }) => void) | null = null;
  terminated = false;
  delivered: AllanJobMessage['type'][] = [];
  private timer: ReturnType<typeof setInterval> | null = null;
  constructor() {
    SlowAllanWorker.made.push(this);
  }
  postMessage(m: { rec: Recording; options: AllanOptions }) {
    const queue: AllanJobMessage[] = [];
    const result = analyzeAllan(m.rec, m.options, (fraction) => queue.push({ type: 'progress', fraction }));
    queue.push({ type: 'done', result, computeS: 0.3 });
    this.timer = setInterval(() => {
      const next = queue.shift();
      if (!next || this.terminated) return this.stop();
      this.delivered.push(next.type);
      this.onmessage?.({ data: next });
    }, 40);
  }
  terminate() {
    this.terminated = true;
    this.stop();
  }
  private stop() {
    if (this.timer) clearInterval(this.timer);
    this.timer = null;
  }
}

afterEach(() => {
  delete g.Worker;
  SlowAllanWorker.made = [];
});

async function storedSession(seed: number) {
  // 20 min at 50 Hz of white noise: a dense grid takes many progress steps
  const rec = syntheticRecording(60_000, 50, Array.from({ length: 6 }, () => ({ whiteN: 0.02 })), seed);
  rec.meta = { sourceFormat: 'simulated', name: `cancel test ${seed}` };
  return saveRecordingAsSession(await labDb(), rec, { name: `cancel test ${seed}`, kind: 'allan', createdEpochMs: seed });
}

/** Runs allanSession and presses cancel once progress passes `at`; returns the result and every fraction seen. */
async function cancelAt(sessionId: string, jobId: number, at: number) {
  const seen: number[] = [];
  let pressed = false;
  const res = await api.allanSession(sessionId, { taus: 'dense' }, jobId, (f) => {
    seen.push(f);
    if (!pressed && f > at) {
      pressed = true;
      api.cancel(jobId);
    }
  });
  return { res, seen, pressed };
}

describe('cancelling an Allan analysis mid-way', () => {
  it('nested workers: terminated at once, progress stops below 1, nothing stored, and the next run completes', async () => {
    g.self ??= globalThis;
    g.Worker = SlowAllanWorker;
    const s = await storedSession(41);
    const sessionsBefore = (await listSessions(await labDb())).length;
    const { res, seen, pressed } = await cancelAt(s.id, 301, 0.2);
    expect(pressed).toBe(true);
    expect(res).toEqual({ ok: false, cancelled: true, message: 'Cancelled.' });
    const last = seen.at(-1)!;
    // stopped after the cancel (> 0.2) and well before the end: the poll (every 50 ms) lets at most
    // two more per-axis messages (1/6 each) through after the one at ~0.35
    expect(last).toBeGreaterThan(0.2);
    expect(last).toBeLessThan(0.9);
    const [job] = SlowAllanWorker.made;
    expect(job.terminated).toBe(true);
    expect(job.delivered).not.toContain('done');
    expect((await listSessions(await labDb())).length).toBe(sessionsBefore);

    const again: number[] = [];
    const next = await api.allanSession(s.id, { taus: 'octave' }, 302, (f) => again.push(f));
    expect(next.ok).toBe(true);
    expect(again.at(-1)).toBe(1);
    if (next.ok) expect(next.value.result.span.samples).toBe(60_000);
  });

  it('in-thread kernel (no Worker): stops at its next poll with progress below 1; the next run completes', async () => {
    const s = await storedSession(42);
    const { res, seen, pressed } = await cancelAt(s.id, 303, 0.3);
    expect(pressed).toBe(true);
    expect(res.ok === false && res.cancelled).toBe(true);
    // the kernel polls after every τ point: the last fraction is the one that pressed cancel
    expect(seen.at(-1)).toBeGreaterThan(0.3);
    expect(seen.at(-1)).toBeLessThan(0.9);
    const next = await api.allanSession(s.id, { taus: 'octave' }, 304, () => undefined);
    expect(next.ok).toBe(true);
  });
});
