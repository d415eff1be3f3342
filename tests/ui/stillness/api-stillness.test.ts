import 'fake-indexeddb/auto';
import { beforeAll, describe, expect, it } from 'vitest';
import { labDb } from '../../../src/storage/db.ts';
import { saveRecordingAsSession } from '../../../src/storage/session-store.ts';
import { simulateScenario } from '../../../src/core/sim/simulate.ts';
import { stillnessApi } from '../../../src/worker/api-stillness.ts';

/** The still-span picker's worker verb: where a handled phone moved, with the plot envelope, in one read. */
let id = '';

beforeAll(async () => {
  const rec = simulateScenario('handled', { preset: 'current-phone-chrome', seed: 5 }).recording;
  const db = await labDb();
  id = (await saveRecordingAsSession(db, rec, { kind: 'free', createdEpochMs: 1, sampleRateHz: 60, name: 'handled' })).id;
});

describe('sessionStillness (worker verb)', () => {
  it('finds the handling and the still span after it, with a six-channel envelope', async () => {
    const r = await stillnessApi.sessionStillness(id, 100);
    if (!r.ok) throw new Error(r.message);
    const { envelope, stillness } = r.value;
    expect(envelope.values).toHaveLength(6);
    expect(envelope.timeS.length).toBeLessThanOrEqual(200);
    expect(stillness.moving).toHaveLength(1);
    expect(stillness.moving[0].startS).toBeGreaterThan(9.5);
    expect(stillness.moving[0].endS).toBeLessThan(18);
    expect(stillness.longestStill!.startS).toBeGreaterThan(stillness.moving[0].endS);
    expect(stillness.stillFraction).toBeGreaterThan(0.7);
    expect(stillness.stillFraction).toBeLessThan(0.9);
  });

  it('says a missing session is missing', async () => {
    const r = await stillnessApi.sessionStillness('nope', 100);
    expect(r.ok).toBe(false);
  });
});
