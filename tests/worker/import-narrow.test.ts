import 'fake-indexeddb/auto';
import { describe, expect, it } from 'vitest';
import { sessionCsvText } from '../../src/core/csv/session-csv-format.ts';
import { importBytes } from '../../src/core/import/import.ts';
import { summarizeRecording } from '../../src/core/recording/summary.ts';
import type { Recording } from '../../src/core/recording/recording.ts';
import { readImport } from '../../src/worker/import-read.ts';
import { labDb } from '../../src/storage/db.ts';
import { readRecording, saveRecordingAsSession } from '../../src/storage/session-store.ts';

/**
 * Issue 18, streaming imports: the parsed file waits for Save with its six channels as Float32
 * (what storage keeps), and its description and summary are made from those Float32 values (the
 * stored session shows the same figures later); what is stored is the same either way.
 */
const f32 = (c: ArrayLike<number>) => Float32Array.from(c);

function noisy(n: number): Recording {
  const t = Float64Array.from({ length: n }, (_, i) => i / 100);
  const c = (k: number) => Float64Array.from({ length: n }, (_, i) => 9.8 * Math.sin(i * 0.0137 + k) + 1e-9 * i);
  return { timeS: t, accMps2: [c(0), c(1), c(2)], gyroDps: [c(3), c(4), c(5)], steps: [], gaps: [], meta: { sourceFormat: 'recorded' } };
}

describe('an import waits for Save with Float32 channels', () => {
  it('channels Float32, summary of the Float32 values, the stored session the same as from the doubles', async () => {
    const text = sessionCsvText(noisy(5000));
    const full = importBytes('a.csv', new TextEncoder().encode(text));
    const parsed = await readImport({ files: [new File([text], 'a.csv', { type: 'text/csv' })] }, () => undefined, async () => undefined);
    expect(parsed.rec.accMps2[0]).toBeInstanceOf(Float32Array);
    expect(parsed.rec.gyroDps[2]).toBeInstanceOf(Float32Array);
    expect(parsed.rec.timeS).toBeInstanceOf(Float64Array); // time stays double (µs over hours)
    const narrowed: Recording = { ...full, accMps2: [f32(full.accMps2[0]), f32(full.accMps2[1]), f32(full.accMps2[2])], gyroDps: [f32(full.gyroDps[0]), f32(full.gyroDps[1]), f32(full.gyroDps[2])] };
    // the summary pinned at full precision before: now that of the values stored (what the session screen shows later)
    expect(parsed.summary).toEqual(summarizeRecording(narrowed));
    expect(parsed.summary).not.toEqual(summarizeRecording(full)); // this data's means differ in float32, so the line above can fail
    expect(Array.from(parsed.rec.accMps2[1])).toEqual(Array.from(Float32Array.from(full.accMps2[1])));
    const db = await labDb();
    const a = await readRecording(db, (await saveRecordingAsSession(db, parsed.rec, { name: 'f32', kind: 'imported', createdEpochMs: 1 })).id);
    const b = await readRecording(db, (await saveRecordingAsSession(db, full, { name: 'f64', kind: 'imported', createdEpochMs: 2 })).id);
    expect(a.accMps2.map((c) => Array.from(c))).toEqual(b.accMps2.map((c) => Array.from(c)));
    expect(a.gyroDps.map((c) => Array.from(c))).toEqual(b.gyroDps.map((c) => Array.from(c)));
    expect(Array.from(a.timeS)).toEqual(Array.from(b.timeS));
  });
});
