import { describe, expect, it } from 'vitest';
import type { Column, Recording } from '../../../src/core/recording/recording.ts';
import { windowCapacity, windowSums, windowSumsPerSample } from '../../../src/core/stillness/window-sums.ts';
import { createRng } from '../../../src/core/random/seeded.ts';

/**
 * windowSums goes window by window, channel by channel (issue 18: the Allan test's stillness
 * check of an 8-hour record); windowSumsPerSample is the sample-by-sample loop it replaced. The
 * two must give the same slots and bit-identical sums on what phones record.
 */
function phoneRecord(seconds: number, rateHz: number, seed: number, make: (n: number) => Column): Recording {
  const rng = createRng(seed);
  const n = Math.round(seconds * rateHz);
  const t: number[] = [];
  let k = 0;
  for (let i = 0; i < n; i++) {
    // Chrome-like: 0.1 ms stamps, jitter, 3 % late by up to 2 frames, a doubled frame now and then,
    // 1 % of them doubled (the slot does not advance), and a 40 s hole (a hidden page) in the middle
    let s = k / rateHz + 0.0004 * rng.normal();
    if (rng.uniform() < 0.03) s += (2 * rng.uniform()) / rateHz;
    if (i === n >> 1) k += 40 * rateHz;
    if (rng.uniform() > 0.01) k++;
    t.push(Math.round(s * 1e4) / 1e4);
  }
  for (let i = 1; i < n; i++) if (t[i] < t[i - 1]) t[i] = t[i - 1];
  const col = (mean: number, sd: number, q: number) => {
    const c = make(n);
    for (let i = 0; i < n; i++) {
      // a short knock at 1/3 of the record, a tilt later on; Chrome's 0.1 rounding where q > 0
      const v = mean + sd * rng.normal() + (Math.abs(i - n / 3) < 20 ? 3 : 0) + (i > 0.8 * n ? 0.7 : 0);
      c[i] = q ? Math.round(v / q) * q : v;
    }
    return c;
  };
  return {
    timeS: Float64Array.from(t),
    accMps2: [col(0.1, 0.02, 0.1), col(-0.2, 0.02, 0), col(9.8, 0.02, 0.1)],
    gyroDps: [col(0.3, 0.1, 0.1), col(-0.1, 0.1, 0), col(0.05, 0.1, 0)],
    steps: [], gaps: [], meta: { sourceFormat: 'simulated' },
  };
}

function bothWays(rec: Recording, W = 1) {
  const n = rec.timeS.length;
  const startS = rec.timeS[0];
  const spanS = rec.timeS[n - 1] - startS;
  const nw = Math.floor(spanS / W) + 1;
  const cap = windowCapacity(spanS, W, n);
  const run = (f: typeof windowSums) => {
    const out = { first: new Int32Array(cap), cnt: new Float64Array(cap), last: new Int32Array(cap), S: new Float64Array(cap * 12), win: new Float64Array(cap), used: 0 };
    out.used = f(rec, startS, W, nw, out.first, out.cnt, out.last, out.S, out.win);
    return out;
  };
  return [run(windowSums), run(windowSumsPerSample)];
}

describe('windowSums (window by window) = windowSumsPerSample, bit for bit', () => {
  for (const [name, make] of [['Float32', (n: number) => new Float32Array(n)], ['Float64', (n: number) => new Float64Array(n)]] as const) {
    it(`${name} columns: late and doubled frames, a 40 s hole, a knock, a tilt, 0.1 rounding`, () => {
      const rec = phoneRecord(600, 60, 7, make);
      const [fast, ref] = bothWays(rec);
      expect(fast.used).toBe(ref.used);
      // 36 000 samples, 1 % of them doubled, last ≈ 594 s of slots: ~595 windows hold samples (not the hole's 40)
      expect(fast.used).toBeGreaterThan(590);
      expect(fast.used).toBeLessThan(600);
      // toEqual compares every element with Object.is: bit-identical, −0 included
      expect(fast).toEqual(ref);
    });
  }

  it('a window of 0.25 s and one of 7 s: the same slots and sums', () => {
    const rec = phoneRecord(120, 100, 9, (n) => new Float32Array(n));
    for (const W of [0.25, 7]) {
      const [fast, ref] = bothWays(rec, W);
      expect(fast.used).toBe(ref.used);
      expect(fast).toEqual(ref);
    }
  });

  it('NaN and ±Infinity samples are skipped as sample by sample (the careful path)', () => {
    const rec = phoneRecord(60, 60, 11, (n) => new Float32Array(n));
    rec.gyroDps[1][100] = NaN;
    rec.accMps2[2][2000] = Infinity;
    rec.accMps2[0][0] = -Infinity; // the very first sample, too
    const [fast, ref] = bothWays(rec);
    expect(fast).toEqual(ref);
    // the skipped samples are not counted: 3 fewer samples than the record holds
    expect(Array.from(ref.cnt.subarray(0, ref.used)).reduce((a, b) => a + b, 0)).toBe(rec.timeS.length - 3);
  });
});
