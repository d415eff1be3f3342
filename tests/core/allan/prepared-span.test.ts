import { describe, expect, it } from 'vitest';
import { analyzeAllan } from '../../../src/core/allan/analyze.ts';
import { chooseSpan, prepareSpan } from '../../../src/core/allan/span.ts';
import { createRng } from '../../../src/core/random/seeded.ts';
import type { Recording } from '../../../src/core/recording/recording.ts';

/**
 * AllanOptions.prepared (issue 18): the span and the timing of its stamps, made by the app's
 * worker with the span proposal, give the analysis analyzeAllan makes without them, to the bit;
 * they are read (a different prepared span is the span analysed) and only for their own From/To.
 */
const rng = createRng(12);
const col = (n: number, m: number) => Float32Array.from({ length: n }, () => m + 0.01 * rng.normal());
function record(timeS: Float64Array): Recording {
  const n = timeS.length;
  return { timeS, accMps2: [col(n, 0), col(n, 0), col(n, 9.8)], gyroDps: [col(n, 0.1), col(n, 0), col(n, 0)], steps: [], gaps: [], meta: { sourceFormat: 'simulated' } };
}
const n = 12_000;
const clean = Float64Array.from({ length: n }, (_, i) => i / 100);
const late = Float64Array.from(Array.from({ length: n }, (_, i) => i).filter((i) => i % 400 !== 7), (i) => i / 100);
const scattered = Float64Array.from({ length: n }, (_, i) => i / 100 + (i % 2 ? 0.003 : -0.003));
// a 20 s hole in the stamps: two spans, the longer analysed
const holed = Float64Array.from({ length: n }, (_, i) => i / 100 + (i >= 4000 ? 20 : 0));

describe('analyzeAllan with the span prepared beforehand', () => {
  const cases: [string, Float64Array, number | undefined, number | undefined][] = [
    ['clean stamps', clean, undefined, undefined],
    ['late frames (on the grid)', late, undefined, undefined],
    ['scattered stamps (resampled)', scattered, undefined, undefined],
    ['a hole in the stamps', holed, undefined, undefined],
    ['From/To given', clean, 10, 100],
  ];
  for (const [what, t, fromS, toS] of cases) {
    it(`${what}: the same result to the bit`, () => {
      const rec = record(t);
      const alone = analyzeAllan(rec, { fromS, toS });
      const prepared = prepareSpan(rec, fromS, toS);
      expect(JSON.stringify(analyzeAllan(rec, { fromS, toS, prepared }))).toBe(JSON.stringify(alone));
    });
  }

  it('is read: a prepared span of the first half is the span analysed', () => {
    const rec = record(clean);
    const half = { ...chooseSpan(rec), end: n / 2 };
    const r = analyzeAllan(rec, { prepared: prepareSpan(rec, undefined, undefined, half) });
    expect(r.span.samples).toBe(n / 2);
    expect(analyzeAllan(rec).span.samples).toBe(n);
  });

  it('is used only for its own From/To', () => {
    const rec = record(clean);
    const half = prepareSpan(rec, undefined, undefined, { ...chooseSpan(rec), end: n / 2 });
    const r = analyzeAllan(rec, { fromS: 0, toS: 119.99, prepared: half });
    expect(r.span.samples).toBe(n);
  });
});
