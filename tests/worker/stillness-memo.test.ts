import 'fake-indexeddb/auto';
import { afterEach, describe, expect, it, vi } from 'vitest';
import { analyzeAllan } from '../../src/core/allan/analyze.ts';
import { detectStillness } from '../../src/core/stillness/detect.ts';
import { labDb } from '../../src/storage/db.ts';
import { saveRecordingAsSession } from '../../src/storage/session-store.ts';
import { api } from '../../src/worker/api.ts';
import { recordStillness } from '../../src/worker/stillness-memo.ts';
import { syntheticRecording } from '../core/allan/synthetic-imu.ts';

/**
 * One stillness report per stored session in the worker (stillness-memo.ts, issue 18): the span
 * proposal prepares it, and the Allan run, the leveling, the drift test and the still-span picker
 * read it instead of scanning the six channels again. Counted on the real detector (wrapped).
 */
vi.mock('../../src/core/stillness/detect.ts', async (importOriginal) => {
  const real = await importOriginal<typeof import('../../src/core/stillness/detect.ts')>();
  return { ...real, detectStillness: vi.fn(real.detectStillness) };
});
const detect = vi.mocked(detectStillness);

afterEach(() => detect.mockClear());

/** 10 min at 50 Hz lying flat, still but for a 20 °/s turn of 4 s in the middle (so the report has a moving span). */
function shakenRecording(seed: number) {
  const rec = syntheticRecording(30_000, 50, Array.from({ length: 6 }, () => ({ whiteN: 0.01 })), seed);
  for (let k = 0; k < 30_000; k++) rec.accMps2[2][k] += 9.81; // lying flat
  for (let k = 15_000; k < 15_200; k++) rec.gyroDps[2][k] += 20;
  rec.meta = { sourceFormat: 'simulated', name: `memo test ${seed}` };
  return rec;
}

const nextTask = () => new Promise((r) => setTimeout(r, 0));

describe('the worker keeps one stillness report per session', () => {
  it('the span proposal prepares it; Allan, leveling, drift and the picker reuse it, with the same notes as a fresh detection', async () => {
    const rec = shakenRecording(7);
    const s = await saveRecordingAsSession(await labDb(), rec, { name: 'memo', kind: 'allan', createdEpochMs: 7 });
    const proposal = await api.allanProposeSpan(s.id);
    expect(proposal.ok).toBe(true);
    expect(detect).toHaveBeenCalledTimes(0); // not inside the proposal's own answer
    await nextTask();
    expect(detect).toHaveBeenCalledTimes(1); // right after it

    const allan = await api.allanSession(s.id, { taus: 'octave' }, 501, () => undefined);
    const level = await api.levelSession(s.id, { gravityMps2: 9.81 });
    const drift = await api.driftSession(s.id, { latDeg: 45, heightM: 0, durationS: 60, profile: { kind: 'none' } }, 502, () => undefined);
    const picker = await api.sessionStillness(s.id, 200);
    expect(detect).toHaveBeenCalledTimes(1);
    expect([allan, level, drift, picker].map((r) => (r.ok ? "ok" : r.message))).toEqual(["ok", "ok", "ok", "ok"]);
    if (!allan.ok || !picker.ok) return;

    // the same notes as the core computing its own report (the stored session reads back the same samples)
    detect.mockClear();
    const alone = analyzeAllan(rec, { taus: 'octave' });
    expect(detect).toHaveBeenCalledTimes(1);
    expect(allan.value.result.notes).toEqual(alone.notes);
    expect(allan.value.result.notes.some((n) => n.code.endsWith('.allanMoved'))).toBe(true);
    expect(picker.value.stillness.moving.length).toBe(1);
  });

  it('a new recording object (the session read again after a change) gets its own report', () => {
    const a = shakenRecording(8);
    const b = shakenRecording(8);
    const ra = recordStillness(a);
    expect(recordStillness(a)).toBe(ra);
    expect(detect).toHaveBeenCalledTimes(1);
    const rb = recordStillness(b);
    expect(rb).not.toBe(ra);
    expect(rb).toEqual(ra); // same samples, same report
    expect(detect).toHaveBeenCalledTimes(2);
  });
});
