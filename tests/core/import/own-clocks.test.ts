import { describe, expect, it } from 'vitest';
import { analyzeAllan } from '../../../src/core/allan/analyze.ts';
import { importBytes } from '../../../src/core/import/import.ts';
import { sliceRecording } from '../../../src/core/recording/recording.ts';
import { phyphoxCsv, phyphoxExport, zip } from './fixtures.ts';

const DEG = 180 / Math.PI;

/** σ_A at τ0 by its definition, ½⟨(y_{k+1} − y_k)²⟩, on the samples as written (independent of src/core/allan). */
function adevAtTau0(y: number[]): number {
  let s = 0;
  for (let k = 1; k < y.length; k++) s += (y[k] - y[k - 1]) ** 2;
  return Math.sqrt(s / (2 * (y.length - 1)));
}

describe('each sensor on its own clock (issue 14)', () => {
  // gyro and accelerometer both at 100 Hz, the gyro's stamps 2.4 ms before the accelerometer's:
  // merged, the gyro is a 0.76/0.24 blend of two samples
  const exp = phyphoxExport({ accHz: 100, gyroHz: 100, durationS: 120, seed: 3 });
  const rec = importBytes('own-clocks.zip', zip(exp.files));

  it('a phyphox import keeps both streams as read; the merged timeline is the accelerometer\'s', () => {
    expect(rec.native).toBeDefined();
    expect(rec.native!.gyro.timeS.length).toBe(exp.gyro.timeS.length);
    expect(rec.native!.acc.timeS.length).toBe(exp.acc.timeS.length);
    // same time base as the merged columns: the gyro's own first stamp is 2.4 ms before sample 0
    expect(rec.native!.gyro.timeS[0]).toBeCloseTo(exp.gyro.timeS[0] - exp.acc.timeS[0], 9);
    expect(rec.native!.gyro.values[0][5]).toBeCloseTo(exp.gyro.xyz[5][0] * DEG, 6);
    expect(rec.meta.extra?.native_streams).toBe('acc gyro');
  });

  it('gyro σ_A at τ0 equals the raw stream\'s within 2 % (the merged one reads low)', () => {
    const r = analyzeAllan(rec);
    for (const [c, axis] of [[0, 'gyro_x'], [1, 'gyro_y']] as const) {
      const truth = adevAtTau0(exp.gyro.xyz.map((v) => v[c] * DEG));
      expect(Math.abs(r.axes[axis].adev[0] / truth - 1)).toBeLessThan(0.02);
      expect(r.axes[axis].taus_s[0]).toBeCloseTo(0.01, 6);
    }
    expect(r.clocks?.gyro?.sample_rate_hz).toBeCloseTo(100, 3);
    expect(r.notes.map((n) => n.code)).toContain('allan.ownClocks');
    // the low-pass the own clock avoids: interpolated at weight 0.24, σ_A(τ0) drops by ≈ 0.8
    const merged = analyzeAllan({ ...rec, native: undefined });
    const truthX = adevAtTau0(exp.gyro.xyz.map((v) => v[0] * DEG));
    expect(merged.axes.gyro_x.adev[0] / truthX).toBeLessThan(0.9);
  });

  it('the accelerometer is analysed on its own samples too, and a span picks the same part of both', () => {
    const r = analyzeAllan(rec, { fromS: 20, toS: 80 });
    const truth = adevAtTau0(exp.acc.xyz.map((v) => v[2]).slice(2000, 8000));
    expect(Math.abs(r.axes.acc_z.adev[0] / truth - 1)).toBeLessThan(0.03); // 6000 samples: σ_A(τ0) to ±1 %
    expect(r.clocks?.acc?.start_s).toBeGreaterThanOrEqual(20);
    expect(r.clocks?.gyro?.end_s).toBeLessThanOrEqual(80);
    expect(r.clocks!.gyro!.samples).toBeGreaterThan(5990);
    // slicing keeps the streams in step with the merged columns
    const part = sliceRecording(rec, 2000, 8000);
    expect(part.native!.gyro.timeS[0]).toBeGreaterThanOrEqual(part.timeS[0]);
    expect(part.native!.gyro.timeS.at(-1)!).toBeLessThanOrEqual(part.timeS.at(-1)!);
  });

  it('streams that share their timestamps are not kept twice', () => {
    const same = phyphoxExport({ accHz: 100, gyroHz: 100, durationS: 5 });
    same.files['Gyroscope.csv'] = phyphoxCsv('gyro', { timeS: same.acc.timeS, xyz: same.gyro.xyz }, {});
    const r = importBytes('same.zip', zip(same.files));
    expect(r.native).toBeUndefined();
    expect(r.timeS.length).toBe(same.acc.timeS.length);
  });
});
