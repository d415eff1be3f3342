import { describe, expect, it } from 'vitest';
import { detectQuantization } from '../../../src/core/recording/quantization.ts';
import { analyzeTiming, detectTimestampGaps, mergeGaps } from '../../../src/core/recording/timing.ts';
import { createRng } from '../../../src/core/random/seeded.ts';

describe('quantization step detection', () => {
  const rng = createRng(1);
  const noisy = (n: number, sd: number, mean = 0) => Float64Array.from({ length: n }, () => mean + rng.normal() * sd);
  const roundTo = (v: Float64Array, q: number) => Float32Array.from(v, (x) => Math.round(x / q) * q);

  it("finds Chrome's 0.1 step in rounded accelerometer data stored as float32", () => {
    const r = detectQuantization(roundTo(noisy(5000, 0.05, 9.8), 0.1));
    expect(r.step).toBe(0.1);
    expect(r.onGridFraction).toBe(1);
  });

  it('finds a 0.01 step and reports how few distinct values a weakly dithered signal takes', () => {
    const r = detectQuantization(roundTo(noisy(5000, 0.004), 0.01));
    expect(r.step).toBe(0.01);
    expect(r.distinctValues).toBeLessThan(10);
  });

  it('reports no step for full-precision data', () => {
    expect(detectQuantization(noisy(5000, 0.01, 9.8)).step).toBeNull();
  });

  it('handles a constant channel and tiny inputs', () => {
    expect(detectQuantization(new Float64Array(100).fill(3)).step).toBeNull();
    expect(detectQuantization(new Float64Array(1)).step).toBeNull();
  });
});

describe('timing and gaps', () => {
  it('derives rate and jitter from timestamps', () => {
    const t = Float64Array.from({ length: 601 }, (_, i) => i / 60);
    const s = analyzeTiming(t);
    expect(s.sampleRateHz).toBeCloseTo(60, 9);
    expect(s.jitterS).toBeLessThan(1e-12);
    expect(s.counts.missedFrames).toBe(0);
  });

  it('marks an interval longer than the bridge limit (0.25 s at 100 Hz) as a gap and merges event gaps', () => {
    const t = Float64Array.from([0, 0.01, 0.02, 0.03, 0.5, 0.51, 0.52]);
    const gaps = detectTimestampGaps(t);
    expect(gaps).toEqual([{ startS: 0.03, endS: 0.5, reason: 'timestamp' }]);
    const merged = mergeGaps([{ startS: 0.035, endS: 0.49, reason: 'hidden' }], gaps);
    expect(merged).toEqual([{ startS: 0.035, endS: 0.49, reason: 'hidden' }]);
  });
});

describe('median by quickselect', () => {
  it('equals the sorted median for odd and even lengths, ties and duplicates', async () => {
    const { median, selectKth } = await import('../../../src/core/recording/select.ts');
    const rng = createRng(5);
    for (const n of [1, 2, 3, 10, 101, 1000, 1001]) {
      const v = Float64Array.from({ length: n }, () => Math.round(rng.normal() * 5));
      const s = Float64Array.from(v).sort();
      const expected = n % 2 ? s[(n - 1) / 2] : 0.5 * (s[n / 2 - 1] + s[n / 2]);
      expect(median(v) + 0).toBe(expected + 0); // +0: Math.round gives −0 for small negatives
      expect(selectKth(Float64Array.from(v), 0)).toBe(s[0]);
      expect(selectKth(Float64Array.from(v), n - 1)).toBe(s[n - 1]);
    }
    expect(median([])).toBeNaN();
  });
});
