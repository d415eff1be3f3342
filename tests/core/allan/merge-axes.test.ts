import { describe, expect, it } from 'vitest';
import { analyzeAllan, mergeAllanResults } from '../../../src/core/allan/analyze.ts';
import { createRng } from '../../../src/core/random/seeded.ts';
import type { Recording } from '../../../src/core/recording/recording.ts';

describe('analysing axis subsets and merging them', () => {
  it('gives exactly the six-axis result (the worker runs acc and gyro on two threads)', () => {
    const rng = createRng(8);
    const n = 20_000;
    const col = (m: number) => Float64Array.from({ length: n }, () => m + 0.01 * rng.normal());
    const rec: Recording = {
      timeS: Float64Array.from({ length: n }, (_, i) => i / 100),
      accMps2: [col(0), col(0), col(9.8)], gyroDps: [col(0.1), col(0), col(0)],
      steps: [], gaps: [], meta: { sourceFormat: 'simulated' },
    };
    const whole = analyzeAllan(rec);
    const merged = mergeAllanResults([
      analyzeAllan(rec, { axes: ['gyro_x', 'gyro_y', 'gyro_z'] }),
      analyzeAllan(rec, { axes: ['acc_x', 'acc_y', 'acc_z'] }),
    ]);
    expect(JSON.stringify(merged)).toBe(JSON.stringify(whole));
    expect(Object.keys(analyzeAllan(rec, { axes: ['acc_z'] }).axes)).toEqual(['acc_z']);
  });

  it('the record notes (stillness) come from the first part; later parts can skip them', () => {
    const rng = createRng(9);
    const n = 20_000;
    const col = (m: number) => Float64Array.from({ length: n }, () => m + 0.01 * rng.normal());
    const accZ = col(9.8);
    for (let i = 10_000; i < 10_300; i++) accZ[i] += 3; // the phone picked up for 3 s mid-record
    const rec: Recording = {
      timeS: Float64Array.from({ length: n }, (_, i) => i / 100),
      accMps2: [col(0), col(0), accZ], gyroDps: [col(0.1), col(0), col(0)],
      steps: [], gaps: [], meta: { sourceFormat: 'simulated' },
    };
    const whole = analyzeAllan(rec);
    const gyroOnly = analyzeAllan(rec, { axes: ['gyro_x', 'gyro_y', 'gyro_z'], recordNotes: false });
    expect(whole.notes.length).toBeGreaterThan(gyroOnly.notes.length); // the movement is noted, and skipped
    const merged = mergeAllanResults([analyzeAllan(rec, { axes: ['acc_x', 'acc_y', 'acc_z'] }), gyroOnly]);
    expect(JSON.stringify(merged)).toBe(JSON.stringify(whole));
  });
});
