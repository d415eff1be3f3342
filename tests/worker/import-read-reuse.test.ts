import { afterEach, describe, expect, it, vi } from 'vitest';
import { sessionCsvText } from '../../src/core/csv/session-csv-format.ts';
import { importBytes } from '../../src/core/import/import.ts';
import type { Recording } from '../../src/core/recording/recording.ts';
import { readImport } from '../../src/worker/import-read.ts';

/**
 * Issue 18: after its first 1 MiB slice an app CSV is read through one reused buffer (a BYOB
 * reader), not one new slice per MiB; the recording is the same as reading it whole, and
 * progress and the cancel check still come once per MiB.
 */
function rows(n: number): Recording {
  const t = Float64Array.from({ length: n }, (_, i) => i / 100);
  const c = (k: number) => Float64Array.from({ length: n }, (_, i) => 9.8 * Math.sin(i * 0.0137 + k) + 1e-9 * i);
  return { timeS: t, accMps2: [c(0), c(1), c(2)], gyroDps: [c(3), c(4), c(5)], steps: [{ label: 'pos1', startS: 10, endS: 20 }], gaps: [], meta: { sourceFormat: 'recorded' } };
}

afterEach(() => vi.restoreAllMocks());

describe('reading an app CSV through one reused buffer', () => {
  it('gives the same recording as the whole bytes, with progress and a cancel check per MiB', async () => {
    const text = sessionCsvText(rows(40_000)); // ≈ 5 MB: the first slice, then about 4 MiB through the reader
    const bytes = new TextEncoder().encode(text);
    const whole = importBytes('a.csv', bytes);
    const stream = vi.spyOn(Blob.prototype, 'stream');
    const progress: number[] = [];
    let checks = 0;
    const parsed = await readImport({ files: [new File([bytes], 'a.csv', { type: 'text/csv' })] }, (f) => progress.push(f), async () => void checks++);
    expect(stream).toHaveBeenCalledTimes(1); // the rest of the file read as one stream, not sliced
    expect(Array.from(parsed.rec.timeS)).toEqual(Array.from(whole.timeS));
    for (let k = 0; k < 3; k++) {
      expect(Array.from(parsed.rec.accMps2[k])).toEqual(Array.from(Float32Array.from(whole.accMps2[k])));
      expect(Array.from(parsed.rec.gyroDps[k])).toEqual(Array.from(Float32Array.from(whole.gyroDps[k])));
    }
    expect(parsed.rec.steps).toEqual(whole.steps);
    const mib = bytes.length / 2 ** 20;
    // one per MiB read (the last partial MiB may not get one): floor and ceil of the size in MiB
    expect(checks).toBeGreaterThanOrEqual(Math.floor(mib));
    expect(checks).toBeLessThanOrEqual(Math.ceil(mib));
    expect(progress.length).toBe(checks);
    expect(progress.every((f, i) => f > 0 && f <= 0.95 && (i === 0 || f > progress[i - 1]))).toBe(true);
  });
});
