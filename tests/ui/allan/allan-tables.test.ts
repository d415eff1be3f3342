import { describe, expect, it } from 'vitest';
import { setLanguage } from '../../../src/ui/i18n/i18n.ts';
import { analyzeAllan, AXIS_NAMES, type AllanResult } from '../../../src/core/allan/analyze.ts';
import { getPreset } from '../../../src/core/sim/presets.ts';
import {
  coefficientRows,
  coefficientsCsv,
  COEFFICIENTS_CSV_HEADER,
  curvesCsv,
  curvesCsvHeader,
  dominantShortTau,
  notIdentifiedReason,
  reasonParts,
  termLabel,
} from '../../../src/ui/screens/allan/allan-tables.ts';
import { comparisonRows, EMPTY_SHEET, sheetFromPreset } from '../../../src/ui/screens/allan/datasheet-model.ts';
import { termSigma } from '../../../src/ui/plots/allan-plot.ts';
import type { AllanTruth } from '../../../src/worker/api-allan.ts';
import { syntheticRecording } from '../../core/allan/synthetic-imu.ts';

// 20 min at 50 Hz of white noise only: N = 0.002 m/s²·√s (acc), 0.03 °/√s (gyro).
const ACC_N = 0.002;
const GYRO_N = 0.03;
const rec = syntheticRecording(60_000, 50, [
  { whiteN: ACC_N }, { whiteN: ACC_N }, { whiteN: ACC_N }, { whiteN: GYRO_N }, { whiteN: GYRO_N }, { whiteN: GYRO_N },
], 7);
const result: AllanResult = analyzeAllan(rec, { taus: 'octave' });

const parse = (csv: string) => csv.trim().split('\n').map((l) => l.split(','));

describe('curves CSV', () => {
  it('tau_s then adev, adev_low, adev_high (unit suffix) and clusters per axis, full precision', () => {
    const rows = parse(curvesCsv(result));
    expect(rows[0]).toEqual(curvesCsvHeader(result));
    expect(rows[0].slice(0, 5)).toEqual(['tau_s', 'acc_x_adev_mps2', 'acc_x_adev_low_mps2', 'acc_x_adev_high_mps2', 'acc_x_clusters']);
    expect(rows[0]).toContain('gyro_z_adev_high_dps');
    expect(rows[0]).toHaveLength(1 + 6 * 4);
    expect(rows).toHaveLength(1 + result.axes.acc_x.taus_s.length);
    const g = rows[0].indexOf('gyro_y_adev_dps');
    rows.slice(1).forEach((r, i) => {
      expect(Number(r[0])).toBe(result.axes.acc_x.taus_s[i]); // String(number) round-trips exactly
      expect(Number(r[g])).toBe(result.axes.gyro_y.adev[i]);
      if (i > 0) expect(Number(r[0])).toBeGreaterThan(Number(rows[i][0]));
    });
  });
});

describe('coefficients', () => {
  it('white noise is found on every axis and is written in base units with its display value', () => {
    const rows = parse(coefficientsCsv(result));
    expect(rows[0]).toEqual(COEFFICIENTS_CSV_HEADER);
    expect(rows).toHaveLength(1 + AXIS_NAMES.length * 5);
    const wn = rows.find((r) => r[0] === 'gyro_x' && r[1] === 'white_noise')!;
    expect(Number(wn[2])).toBe(result.axes.gyro_x.coefficients.white_noise!.value);
    expect(wn[3]).toBe('deg/s*sqrt(s)');
    expect(wn[4]).toBe('1');
    // 60 000 samples: the slope line rests on points with ≲ 2 % error; 10 % is ≥ 5 σ
    expect(Math.abs(Number(wn[2]) / GYRO_N - 1)).toBeLessThan(0.1);
    expect(Number(wn[9])).toBeCloseTo(Number(wn[2]) * 60, 10); // °/√s → °/√h
    expect(wn[10]).toBe('°/√h');
  });
  it('a missing term says "not identifiable" and why; display rows carry the units people use', () => {
    const rows = parse(coefficientsCsv(result));
    const b = rows.find((r) => r[0] === 'acc_x' && r[1] === 'bias_instability')!;
    expect(b[2]).toBe('');
    expect(b[6]).toBe('not identifiable');
    expect(b.slice(11).join(',')).toMatch(/floor|slope 0/);
    const acc = coefficientRows(result, 'acc').find((r) => r.axis === 'acc_y' && r.term === 'white_noise')!;
    expect(acc.display.map((d) => d.unit)).toEqual(['m/s/√h', 'µg/√Hz']);
    expect(acc.display[1].value).toBeCloseTo((acc.coefficient!.value / 9.80665) * 1e6, 6);
    expect(notIdentifiedReason(result.axes.gyro_x, 'random_walk')).toMatch(/slope \+½/);
  });
  it('white noise dominates the short-τ end of both sensors', () => {
    expect(dominantShortTau(result, 'acc')).toBe('white_noise');
    expect(dominantShortTau(result, 'gyro')).toBe('white_noise');
  });
  it('slope lines pass through the reading point: σ(1 s) = N, σ(√3) = Q, σ(3 s) = K, σ = 0.664·B', () => {
    expect(termSigma('white_noise', 0.5, 1)).toBeCloseTo(0.5, 14);
    expect(termSigma('quantization', 0.5, Math.sqrt(3))).toBeCloseTo(0.5, 14);
    expect(termSigma('random_walk', 0.5, 3)).toBeCloseTo(0.5, 14);
    expect(termSigma('ramp', 0.5, Math.SQRT2)).toBeCloseTo(0.5, 14);
    expect(termSigma('bias_instability', 1, 1234)).toBeCloseTo(0.6643, 4);
    expect(termSigma('white_noise', 1, 4)).toBeCloseTo(0.5, 14); // slope −½
  });
});

describe('data-sheet comparison', () => {
  it('a preset becomes one value per quantity (mean of three axes), in data-sheet units', () => {
    const p = getPreset('iphone4-paper')!;
    const s = sheetFromPreset(p);
    // the paper's iPhone 4: Table 3 ARW (94.2 + 106.3 + 123.1) / 3 °/h/√Hz ÷ 60 = 1.7978 °/√h
    expect(s.arw).toBeCloseTo((94.2 + 106.3 + 123.1) / 3 / 60, 12);
    expect(s.gyroB).toBeCloseTo(0.5, 12); // our choice (the paper identifies none), °/h
    expect(s.accB).toBeCloseTo((25 + 30 + 35) / 3, 12); // Table 3, mGal
  });
  it('measured, data sheet, simulated truth and their ratio per axis', () => {
    const truth = {
      gyro: { n: [GYRO_N, GYRO_N, GYRO_N], b: [0.01, 0.01, 0.01], k: [0, 0, 0] },
      accel: { n: [ACC_N, ACC_N, ACC_N], b: [1e-3, 1e-3, 1e-3], k: [0, 0, 0] },
      preset: 'test', provenance: null,
    } as unknown as AllanTruth;
    const rows = comparisonRows(result, { ...EMPTY_SHEET, arw: 2 }, truth);
    const arw = rows.find((r) => r.quantity.key === 'arw' && r.axis === 'gyro_x')!;
    expect(arw.truth).toBeCloseTo(GYRO_N * 60, 12);
    expect(arw.measured).toBeCloseTo(result.axes.gyro_x.coefficients.white_noise!.value * 60, 12);
    expect(arw.ratio).toBeCloseTo(arw.measured! / 2, 12);
    const accB = rows.find((r) => r.quantity.key === 'accB' && r.axis === 'acc_z')!;
    expect(accB.truth).toBeCloseTo(100, 9); // 1e-3 m/s² = 100 mGal
    expect(accB.sheet).toBeNull();
    expect(accB.ratio).toBeNull();
  });
});

describe('in Chinese', () => {
  const CJK = /[\u3400-\u9fff]/;
  it('the table words are translated, the coefficients CSV (reasons included) stays English', () => {
    const en = coefficientsCsv(result);
    setLanguage('zh-CN');
    try {
      expect(coefficientsCsv(result)).toBe(en);
      expect(CJK.test(en)).toBe(false);
      expect(notIdentifiedReason(result.axes.gyro_x, 'random_walk')).toMatch(/slope \+½/);
      expect(termLabel('bias_instability')).toBe('零偏不稳定性 B');
      // White noise only: no rate random walk, and no core note says why, so the screen's own reason shows.
      const r = reasonParts(result.axes.gyro_x, 'random_walk');
      expect(r.text).toMatch(/速率随机游走/);
    } finally {
      setLanguage('en');
    }
  });
});
