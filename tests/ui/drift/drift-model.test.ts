import { describe, expect, it } from 'vitest';
import { setLanguage } from '../../../src/ui/i18n/i18n.ts';

const CJK = /[\u3400-\u9fff]/;
import { exampleSessions } from '../../../src/core/sim/examples.ts';
import { runDrift, type PredictedRow } from '../../../src/core/ins/drift.ts';
import type { CalibrationProfile } from '../../../src/core/calibration/profile.ts';
import { predict, profileNoise, type DriftSessionResult } from '../../../src/worker/api-drift.ts';
import {
  comparisonTables,
  dominantError,
  fmtDrift,
  noiseSpread,
  predictedVelocity,
  PREDICTION_VALID_S,
  resultNotes,
  seriesCsv,
  tableCsv,
  validPredictions,
} from '../../../src/ui/screens/drift/drift-model.ts';

const row = (o: Partial<PredictedRow>): PredictedRow => ({
  t_s: 10, acc_bias_east_m: 0, acc_bias_north_m: 0, acc_bias_speed_mps: 0, gyro_bias_east_m: 0, gyro_bias_north_m: 0,
  gyro_bias_speed_mps: 0, horizontal_m: 0, tilt_deg: 0, heading_change_deg: 0, vrw_speed_mps: 0, vrw_position_m: 0,
  arw_attitude_deg: 0, arw_position_m: 0, ...o,
});

describe('predicted velocity from the bias laws', () => {
  it('is b·t for ½·b·t² and g·ε·t²/2 for g·ε·t³/6 (hand-worked)', () => {
    // b = 0.01 m/s², t = 10 s: ½·b·t² = 0.5 m → v = b·t = 0.1 m/s
    expect(predictedVelocity(row({ acc_bias_east_m: 0.5 })).eastMps).toBeCloseTo(0.1, 12);
    // g = 9.8, ε = 1e-4 rad/s, t = 10 s: p = 9.8e-4·1000/6, v = 9.8e-4·100/2 = 0.049 m/s
    expect(predictedVelocity(row({ gyro_bias_north_m: (9.8e-4 * 1000) / 6 })).northMps).toBeCloseTo(0.049, 12);
    expect(predictedVelocity(row({ t_s: 0, acc_bias_east_m: 1 }))).toEqual({ eastMps: 0, northMps: 0 });
  });

  it('noise spread: horizontal RMS is √2 × the per-axis 1σ, ARW velocity g·ARW·t^{3/2}/√3', () => {
    const n = noiseSpread(row({ t_s: 100, vrw_position_m: 3, arw_position_m: 4, vrw_speed_mps: 0, arw_attitude_deg: 0.5 }), 9.8, 0.03);
    expect(n.horizontalM).toBeCloseTo(Math.SQRT2 * 5, 12);
    const arwRad = (0.03 * Math.PI) / 180;
    expect(n.speedMps).toBeCloseTo((Math.SQRT2 * 9.8 * arwRad * 1000) / Math.sqrt(3), 12);
    expect(n.tiltDeg).toBeCloseTo(0.5 * Math.SQRT2, 12);
    expect(n.headingDeg).toBe(0.5);
  });
});

describe('profile noise coefficients', () => {
  const base = { format: 'inertial-lab-calibration', version: 1, gravity: 9.8 } as unknown as CalibrationProfile;
  it('reads the simulator truth layout (per-axis n, mean of the axes)', () => {
    const p = { ...base, noise: { accel: { n: [0.002, 0.002, 0.005] }, gyro: { n: [0.03, 0.03, 0.03] } } };
    const n = profileNoise(p)!;
    expect(n.vrwMpsPerRtS).toBeCloseTo(0.003, 15);
    expect(n.arwDegPerRtS).toBeCloseTo(0.03, 15);
  });
  it('reads flat numbers and says null when there is nothing', () => {
    expect(profileNoise({ ...base, noise: { vrw_mps_per_rt_s: 0.01, arw_deg_per_rt_s: 0.2 } })).toEqual({ vrwMpsPerRtS: 0.01, arwDegPerRtS: 0.2 });
    expect(profileNoise(base)).toBeNull();
    expect(profileNoise({ ...base, noise: { accel: { n: 'x' } } })).toBeNull();
  });
});

describe('drift screen model on the example drift session (simulated, known truth)', () => {
  const ex = exampleSessions().find((e) => e.id === 'example-drift')!;
  const { recording, truth } = ex.generate();
  const opts = { latDeg: truth.scenario.lat_deg, heightM: truth.scenario.height_m };
  const raw = runDrift(recording, opts);
  const compensated = runDrift(recording, { ...opts, profile: truth });
  const res: DriftSessionResult = {
    raw,
    compensated,
    profileName: truth.name!,
    profileSource: 'truth',
    prediction: predict(truth, compensated, raw.series.t_s, [30, 60, 120]),
    sessionDurationS: 120,
    usedDurationS: raw.duration_s,
    stillness: { startS: 0, endS: 120, moving: [], longestStill: { startS: 0, endS: 120 }, stillFraction: 1 },
  };
  const student = { atS: 60, horizontalM: 100, speedMps: 2 };

  it('tables carry the runs’ own numbers, the prediction and the student’s guess at 60 s', () => {
    const t = comparisonTables(res, student);
    expect(t.map((q) => q.key)).toEqual(['horizontal_m', 'horizontal_speed_mps', 'up_m', 'tilt_deg', 'heading_change_deg']);
    const pos = t[0];
    expect(pos.rows.map((r) => r.tS)).toEqual([30, 60, 120]);
    expect(pos.rows[2].raw).toBe(raw.table[2].horizontal_m);
    expect(pos.rows[2].compensated).toBe(compensated.table[2].horizontal_m);
    expect(pos.rows[1].student).toBe(100);
    expect(pos.rows[0].student).toBeNull();
    expect(t[1].rows[1].student).toBe(2);
    expect(t[2].rows[0].predicted).toBeNull(); // no prediction for the vertical channel
    // The paper's iPhone 4 (Tables 3–5) levels itself here: the horizontal accelerometer bias goes
    // into the leveling and its gyro biases are small (13, 3, −25 °/h), so the raw run is the bias
    // laws plus white noise: within 3× the predicted 1σ RMS of the prediction at every table time.
    for (const r of pos.rows) expect(Math.abs(r.raw - r.predicted!)).toBeLessThan(3 * r.noise!);
    expect(pos.rows[2].noise!).toBeGreaterThan(50); // ARW 1.57 °/√h: ~160 m per axis at 120 s
    // Calibrated with the truth, what is left is white noise: within 3× the predicted 1σ RMS.
    expect(pos.rows[2].compensated!).toBeLessThan(3 * pos.rows[2].noise!);
  });

  it('the table CSV parses back: compensated horizontal drift at 120 s within the noise spread', () => {
    const text = tableCsv(res, 'Drift, "example"', student);
    const lines = text.trim().split('\n');
    expect(lines.filter((l) => l.startsWith('#')).length).toBe(10);
    expect(lines).toContain(lines.find((l) => l.startsWith('# paper_iphone4_after_120_s: ')));
    const body = lines.filter((l) => !l.startsWith('#'));
    const header = body[0].split(',');
    expect(header.slice(0, 3)).toEqual(['t_s', 'evaluated_at_s', 'raw_horizontal_m']);
    expect(header).toContain('compensated_horizontal_speed_mps');
    expect(header).toContain('student_horizontal_m');
    const r120 = Object.fromEntries(header.map((k, i) => [k, body[3].split(',')[i]]));
    expect(Number(r120.t_s)).toBe(120);
    expect(Number(r120.raw_horizontal_m)).toBe(raw.table[2].horizontal_m); // full precision
    expect(Number(r120.compensated_horizontal_m)).toBe(compensated.table[2].horizontal_m);
    expect(Number(r120.compensated_horizontal_m)).toBeLessThan(3 * comparisonTables(res, student)[0].rows[2].noise!);
    expect(r120.student_horizontal_m).toBe('');
    expect(body[1]).toMatch(/^30,30,\d+\.\d+,/); // '.' decimal, comma separated
  });

  it('the series CSV has one row per second with raw, compensated and predicted columns', () => {
    const text = seriesCsv(res, 'x', null);
    const body = text.trim().split('\n').filter((l) => !l.startsWith('#'));
    const header = body[0].split(',');
    expect(header).toEqual(expect.arrayContaining(['t_s', 'raw_east_m', 'raw_heading_deg', 'compensated_v_up_mps', 'predicted_north_m', 'predicted_tilt_deg']));
    expect(header.length).toBe(1 + 9 + 9 + 6);
    expect(body.length - 1).toBe(raw.series.t_s.length);
    const last = body[body.length - 1].split(',').map(Number);
    expect(last[0]).toBe(raw.series.t_s[raw.series.t_s.length - 1]);
    expect(last[header.indexOf('compensated_north_m')]).toBe(compensated.series.north_m[compensated.series.north_m.length - 1]);
    expect(last.every(Number.isFinite)).toBe(true);
  });

  it('notes say what the prediction left out; the dominant error is named', () => {
    const notes = resultNotes(res, false);
    expect(notes.some((n) => n.includes('leveling cancels it'))).toBe(true);
    expect(notes.some((n) => n.includes('integrated freely'))).toBe(true);
    expect(new Set(notes).size).toBe(notes.length);
    expect(dominantError(res)).toMatch(/the gyro bias .* dominates/);
  });

  it('predicted curves stop at 10 min (bias laws only hold well inside the Schuler period)', () => {
    const rows = [0, 300, 600, 601, 7200].map((t) => row({ t_s: t }));
    expect(validPredictions(rows).map((r) => r.t_s)).toEqual([0, 300, 600]);
    expect(PREDICTION_VALID_S).toBe(600);
    const long = { ...res, raw: { ...raw, series: { ...raw.series, t_s: Float64Array.of(0, 7199) } } };
    expect(resultNotes(long, true).some((n) => n.includes('predicted curves stop at 10 min'))).toBe(true);
    expect(resultNotes(res, true).some((n) => n.includes('predicted curves stop'))).toBe(false);
    expect(resultNotes(res, true).some((n) => n.includes('integrated freely'))).toBe(false);
  });

  it('with an entered attitude the accelerometer bias stays in the prediction', () => {
    const entered = runDrift(recording, { ...opts, attitude: { rollDeg: 0, pitchDeg: 0, headingDeg: 0 }, profile: truth });
    const p = predict(truth, entered, entered.series.t_s, [60]);
    expect(p.leveledAccBiasRemoved).toBe(false);
    expect(Math.hypot(p.table[0].acc_bias_east_m, p.table[0].acc_bias_north_m)).toBeGreaterThan(1);
    const lev = res.prediction!.table[1];
    // leveling: the horizontal part of C_b^n·b_a is removed (round-off only)
    expect(Math.hypot(lev.acc_bias_east_m, lev.acc_bias_north_m)).toBeLessThan(1e-9);
  });

  it('in Chinese: the screen’s own notes, the core notes and titles are translated, both CSVs stay English', () => {
    const enTable = tableCsv(res, 'ex', student);
    const enSeries = seriesCsv(res, 'ex', student);
    const enNotes = resultNotes(res, false);
    setLanguage('zh-CN');
    try {
      expect(tableCsv(res, 'ex', student)).toBe(enTable);
      expect(seriesCsv(res, 'ex', student)).toBe(enSeries);
      expect(CJK.test(enTable)).toBe(false);
      const zh = resultNotes(res, false);
      expect(zh.length).toBe(enNotes.length);
      for (const n of res.raw.notes.filter((x) => enNotes.includes(x.text))) expect(zh).not.toContain(n.text); // core: translated
      expect(zh.some((n) => n.startsWith('初始横滚角和俯仰角由前'))).toBe(true);
      // no English sentence left in any note (symbols such as ½·b·t², dt, INS and units aside)
      for (const n of zh) expect(n.replace(/\b(INS|dt|ENU|NaN|min|m\/s²?|s)\b/g, '')).not.toMatch(/[A-Za-z]{4,}(\s+[A-Za-z]{2,}){1,}/);
      expect(zh.some((n) => n.includes('调平把它抵消了'))).toBe(true);
      expect(comparisonTables(res, student)[0].title).toBe('水平位置漂移');
      expect(dominantError(res)).toMatch(/陀螺仪零偏.*占主导/);
    } finally {
      setLanguage('en');
    }
  });
});

describe('fmtDrift', () => {
  it('three significant figures, integers from 100, exponent below 0.001', () => {
    expect(fmtDrift(44568.2)).toBe('44568');
    expect(fmtDrift(215.31)).toBe('215');
    expect(fmtDrift(3.5417)).toBe('3.54');
    expect(fmtDrift(-0.08401)).toBe('-0.0840');
    expect(fmtDrift(0.00001234)).toBe('1.2e-5');
    expect(fmtDrift(0)).toBe('0');
    expect(fmtDrift(NaN)).toBe('—');
    expect(fmtDrift(null)).toBe('—');
  });
});
