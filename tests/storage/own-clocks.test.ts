import 'fake-indexeddb/auto';
import { openDB } from 'idb';
import { describe, expect, it } from 'vitest';
import { openLabDb } from '../../src/storage/db.ts';
import { deleteSession, listSessions, readRecording, saveRecordingAsSession } from '../../src/storage/session-store.ts';
import type { Recording, SensorStream } from '../../src/core/recording/recording.ts';

let dbCount = 0;

function stream(n: number, rateHz: number, t0: number, base: number): SensorStream {
  const timeS = Float64Array.from({ length: n }, (_, i) => t0 + i / rateHz);
  const col = (c: number) => Float64Array.from({ length: n }, (_, i) => base + c + Math.sin(i) * 0.01);
  return { timeS, values: [col(0), col(1), col(2)] };
}

function importedRecording(): Recording {
  const acc = stream(500, 100, 0, 9);
  const gyro = stream(1000, 200, -0.0024, 1);
  const n = acc.timeS.length;
  const z = () => new Float64Array(n);
  return {
    timeS: acc.timeS.slice(), accMps2: acc.values.map((c) => c.slice()) as Recording['accMps2'], gyroDps: [z(), z(), z()],
    steps: [], gaps: [], meta: { sourceFormat: 'phyphox', extra: { native_streams: 'acc gyro' } }, native: { acc, gyro },
  };
}

describe('each sensor on its own clock, stored (DB version 2)', () => {
  it('an import keeps its own streams through IndexedDB; deleting the session removes them', async () => {
    const db = await openLabDb(`own-${dbCount++}`);
    const rec = importedRecording();
    const s = await saveRecordingAsSession(db, rec, { name: 'imp', kind: 'imported', createdEpochMs: 1 });
    const back = await readRecording(db, s.id);
    expect(back.native).toBeDefined();
    expect(back.native!.gyro.timeS.length).toBe(1000);
    for (let i = 0; i < 1000; i += 97) {
      expect(Math.abs(back.native!.gyro.timeS[i] - rec.native!.gyro.timeS[i])).toBeLessThan(1e-6); // Float32 offsets within 1 s
      expect(back.native!.gyro.values[2][i]).toBeCloseTo(rec.native!.gyro.values[2][i], 5); // Float32 values
    }
    expect(s.bytes).toBeGreaterThan(500 * 28 + 1500 * 16 - 1); // the streams count in the size
    await deleteSession(db, s.id);
    expect(await db.count('streams')).toBe(0);
    expect(await listSessions(db)).toEqual([]);
  });

  it('a recording without own streams stores none', async () => {
    const db = await openLabDb(`own-${dbCount++}`);
    const rec = importedRecording();
    delete rec.native;
    delete rec.meta.extra;
    const s = await saveRecordingAsSession(db, rec, { name: 'plain', kind: 'imported', createdEpochMs: 1 });
    expect(await db.count('streams')).toBe(0);
    expect((await readRecording(db, s.id)).native).toBeUndefined();
  });

  it('a version-1 database opens unchanged after the upgrade, with the new store', async () => {
    const name = `v1-${dbCount++}`;
    // what today's v1 code wrote: a session, one chunk, a profile, a setting
    const v1 = await openDB(name, 1, {
      upgrade(db) {
        db.createObjectStore('sessions', { keyPath: 'id' }).createIndex('by-created', 'createdEpochMs');
        db.createObjectStore('chunks', { keyPath: ['sessionId', 'seq'] });
        db.createObjectStore('profiles', { keyPath: 'id' });
        db.createObjectStore('settings');
      },
    });
    const session = {
      id: 's1', name: 'old', kind: 'free', status: 'complete', createdEpochMs: 5, updatedEpochMs: 6, meta: { sourceFormat: 'recorded' },
      steps: [], gaps: [], sampleCount: 2, firstTimeS: 0, lastTimeS: 0.1, chunkCount: 1, bytes: 120,
    };
    await v1.put('sessions', session);
    await v1.put('chunks', { sessionId: 's1', seq: 0, t0S: 0, dtS: Float32Array.from([0, 0.1]), values: Float32Array.from({ length: 12 }, (_, i) => i) });
    await v1.put('profiles', { id: 'p1', name: 'mine', createdEpochMs: 1, profile: { format: 'inertial-lab-calibration' } });
    await v1.put('settings', { lang: 'zh-CN' }, 'prefs');
    v1.close();

    const db = await openLabDb(name);
    expect(db.version).toBe(2);
    expect([...db.objectStoreNames].sort()).toEqual(['chunks', 'profiles', 'sessions', 'settings', 'streams']);
    expect(await db.get('sessions', 's1')).toEqual(session);
    expect(await db.get('profiles', 'p1')).toMatchObject({ name: 'mine' });
    expect(await db.get('settings', 'prefs')).toEqual({ lang: 'zh-CN' });
    const rec = await readRecording(db, 's1');
    expect(Array.from(rec.accMps2[1])).toEqual([2, 3]);
    expect(rec.native).toBeUndefined();
  });
});
