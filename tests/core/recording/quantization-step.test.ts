import { describe, expect, it } from 'vitest';
import { detectQuantization, quantizationStep } from '../../../src/core/recording/quantization.ts';
import type { Column } from '../../../src/core/recording/recording.ts';
import { createRng } from '../../../src/core/random/seeded.ts';

/**
 * quantizationStep gives a candidate grid up once 1 % of the values missed it (issue 18: the
 * stillness check's rounding step of six channels); its step must be detectQuantization's.
 */
describe('quantizationStep = detectQuantization(...).step', () => {
  const rng = createRng(18);
  const channel = (n: number, mean: number, sd: number, q: number, offGrid = 0, f32 = true): Column => {
    const c = f32 ? new Float32Array(n) : new Float64Array(n);
    for (let i = 0; i < n; i++) {
      const v = mean + sd * rng.normal() + (i > n / 2 ? 1.5 * (i - n / 2) : 0) * (q === 0.1 ? 0.01 : 0);
      c[i] = q ? Math.round(v / q) * q : v;
      if (i < offGrid) c[i] += 0.0371; // the first values off the grid
    }
    return c;
  };
  const cases: [string, Column, number | null][] = [
    ['Chrome 0.1 m/s² accelerometer at 9.8', channel(20000, 9.8, 0.05, 0.1), 0.1],
    ['Chrome 0.1 °/s gyro, quiet then turning', channel(20000, 0.02, 0.04, 0.1), 0.1],
    ['the paper’s 1 mg grid (Float32)', channel(20000, 9.80665, 0.02, 0.00980665), 0.00980665],
    ['0.1 grid, 0.5 % of the values off it (passes)', channel(20000, 0.3, 0.2, 0.1, 100), 0.1],
    ['0.1 grid, 2 % of the values off it (fails)', channel(20000, 0.3, 0.2, 0.1, 400), null],
    ['unrounded Float32 noise', channel(20000, 9.81, 0.002, 0), null],
    ['unrounded Float64 noise', channel(20000, 0.1, 0.01, 0, 0, false), null],
    ['a constant', new Float32Array(500).fill(9.8), null],
    ['two values off any decimal grid', Float64Array.from({ length: 400 }, (_, i) => (i % 2 ? 9.8149 : 9.81)), null],
  ];
  for (const [name, values, expected] of cases) {
    it(name, () => {
      const full = detectQuantization(values);
      // the expected step pins the case down (a test that cannot silently compare null with null)
      if (expected === null) expect(full.step).toBeNull();
      else expect(full.step).toBeCloseTo(expected, 7); // fitted to Float32 values: 7 digits
      expect(quantizationStep(values)).toBe(full.step);
    });
  }
});
