import 'fake-indexeddb/auto';
import { strFromU8, unzipSync } from 'fflate';
import { beforeAll, describe, expect, it } from 'vitest';
import { exampleSessions } from '../../../src/core/sim/examples.ts';
import { simulateScenario } from '../../../src/core/sim/simulate.ts';
import { summarizeRecording } from '../../../src/core/recording/summary.ts';
import type { Recording } from '../../../src/core/recording/recording.ts';
import { labDb } from '../../../src/storage/db.ts';
import { saveRecordingAsSession } from '../../../src/storage/session-store.ts';
import type { Prediction } from '../../../src/storage/prediction-store.ts';
import { allanApi } from '../../../src/worker/api-allan.ts';
import { calibrationApi } from '../../../src/worker/api-calibration.ts';
import { driftApi } from '../../../src/worker/api-drift.ts';
import { levelingApi } from '../../../src/worker/api-leveling.ts';
import type { WorkerResult } from '../../../src/worker/result.ts';
import { setLanguage } from '../../../src/ui/i18n/i18n.ts';
import { buildReportModel, driftStudent, fileStem, sessionRows, withSd, type LabReportModel, type LabResult } from '../../../src/ui/report/report-model.ts';
import { signedVerdict } from '../../../src/ui/report/prediction-compare.ts';
import { zipReport } from '../../../src/ui/report/report-zip.ts';

const noProgress = () => undefined;
const value = <T>(r: WorkerResult<T>): T => {
  if (!r.ok) throw new Error(r.message);
  return r.value;
};
const pred = (lab: Prediction['lab'], values: Prediction['values']): Prediction => ({ lab, sessionId: 's', createdEpochMs: 1, values });
const tableIds = (m: LabReportModel) => m.sections.flatMap((s) => s.tables.map((t) => t.id));

/** An example session with its truth in meta.extra, as the app stores it. */
function example(id: string): Recording {
  const ex = exampleSessions().find((e) => e.id === id)!;
  const { recording, truth } = ex.generate();
  recording.meta = { ...recording.meta, name: ex.title.text, extra: { ...recording.meta.extra, truth: JSON.stringify(truth) } };
  return recording;
}

const results: Partial<Record<LabResult['lab'], LabResult>> = {};
let driftRec: Recording;

beforeAll(async () => {
  setLanguage('en');
  const db = await labDb();
  const store = async (rec: Recording, kind: 'drift' | 'calibration' | 'leveling' | 'allan') =>
    (await saveRecordingAsSession(db, rec, { name: rec.meta.name ?? kind, kind, createdEpochMs: 1 })).id;
  driftRec = example('example-drift');
  const site = { latDeg: 30.5, heightM: 30 };
  results.drift = { lab: 'drift', value: value(await driftApi.driftSession(await store(driftRec, 'drift'), { ...site, profile: { kind: 'truth' } }, 1, noProgress)) };
  const calib = example('example-calibration');
  results.calibration = { lab: 'calibration', value: value(await calibrationApi.calibrateSession(await store(calib, 'calibration'), { gravityMps2: 9.7932 }, 2, noProgress)) };
  const level = example('example-leveling');
  results.leveling = { lab: 'leveling', value: value(await levelingApi.levelSession(await store(level, 'leveling'), { gravityMps2: 9.7932, truthProfile: true })) };
  // 10 min static: enough τ range for white noise, short enough for a fast test
  const { recording } = simulateScenario('static', { preset: 'iphone4-paper', rateHz: 60, durationS: 600, seed: 7 });
  recording.meta = { ...recording.meta, name: 'static 10 min' };
  results.allan = { lab: 'allan', value: value(await allanApi.allanSession(await store(recording, 'allan'), {}, 3, noProgress)) };
}, 60_000);

describe('report model: drift', () => {
  it('has the five comparison tables, three plots, two CSVs, and the prediction beside the raw INS', () => {
    const r = results.drift!;
    const m = buildReportModel(r, 'Drift test: 120 s still', pred('drift', { atS: 60, horizontalM: 250 }));
    expect(m.sections.map((s) => s.id)).toEqual(['drift-tables', 'drift-paper']);
    expect(tableIds(m)).toEqual(['drift-horizontal_m', 'drift-horizontal_speed_mps', 'drift-up_m', 'drift-tilt_deg', 'drift-heading_change_deg', 'paper-drift']);
    const pos = m.sections[0].tables[0];
    expect(pos.head).toEqual(['t (s)', 'raw (m)', 'calibrated (m)', 'predicted (m)', 'noise 1σ (m)', 'yours (m)']);
    expect(pos.rows.map((row) => row[0])).toEqual(['15', '30', '60', '120']); // times from the 2-min run's length
    expect(pos.rows[2][5]).toBe('250'); // the student's 250 m in the 60 s row
    expect(m.plots.map((p) => p.key)).toEqual(['drift-position', 'drift-velocity', 'drift-attitude']);
    expect(m.csvFiles.map((f) => f.name)).toEqual(['drift-Drift_test_120_s_still-series.csv', 'drift-Drift_test_120_s_still-table.csv']);
    expect(m.csvFiles[1].text).toContain('# student_prediction: at 60 s: 250 m, - m/s');
    const raw60 = r.lab === 'drift' ? r.value.raw.table.find((x) => x.t_s === 60)!.horizontal_m : NaN;
    expect(m.predictions).toHaveLength(1);
    expect(m.predictions[0].predicted).toBe('250 m');
    // levelled from its own accelerometer, Table 4's errors are levelled away; Table 5's b_x = 13 °/h
    // drifts (1/6)·g·b_g·t³ ≈ 22 m at 60 s, plus angle random walk (σ ≈ 28 m per axis at 60 s)
    expect(raw60).toBeGreaterThan(5);
    expect(m.predictions[0].measured).toBe(`${raw60.toPrecision(3)} m`); // fmtDrift: 3 significant figures below 100 m
    expect(m.predictions[0].verdict).toBe(`${(raw60 / 250).toPrecision(3)}× your value`); // ratio, 3 significant figures
    expect(m.profileName).not.toBeNull();
  });

  it('without a prediction: no "yours" column and no prediction rows', () => {
    const m = buildReportModel(results.drift!, 'd', null);
    expect(m.sections[0].tables[0].head).not.toContain('yours (m)');
    expect(m.predictions).toEqual([]);
    expect(driftStudent(null)).toBeNull();
    expect(driftStudent(pred('drift', { atS: 60 }))).toBeNull(); // nothing entered
  });
});

describe('report model: calibration', () => {
  it("names the screen's parameter, matrix and quality tables, two plots and the parameters CSV", () => {
    const m = buildReportModel(results.calibration!, 'Six-position', null);
    expect(m.sections.map((s) => s.builtin)).toEqual(['accel', 'gyro', undefined, 'accel-matrix', 'gyro-matrix', 'quality']);
    expect(m.sections[2].id).toBe('calibration-paper'); // Tables 4 and 5 beside the estimates
    expect(tableIds(m)).toEqual(['paper-calib-acc', 'paper-calib-gyro']);
    expect(m.plots.map((p) => p.key)).toEqual(['calibration-acc', 'calibration-gyro']);
    expect(m.csvFiles).toHaveLength(1);
    expect(m.csvFiles[0].name).toBe('calibration-Six-position-parameters.csv');
    expect(m.csvFiles[0].text.split('\n')[0]).toContain(',');
  });

  it('compares the sign and size of the predicted biases with the estimates', () => {
    const r = results.calibration!;
    if (r.lab !== 'calibration') throw new Error('lab');
    const bz = r.value.accel_params.bias_mgal[2];
    const m = buildReportModel(r, 'c', pred('calibration', { accZBiasMgal: -bz, gyroXBiasDph: r.value.gyro_params.bias_dph[0] / 2 }));
    expect(m.predictions.map((p) => p.id)).toEqual(['calibration-acc-z', 'calibration-gyro-x']);
    expect(m.predictions[0].verdict).toBe('sign wrong; 1.00× your value');
    expect(m.predictions[1].verdict).toBe('sign right; 2.00× your value');
  });
});

describe('report model: leveling', () => {
  it('has one angle table with a roll and a pitch row per position and the pos1 prediction', () => {
    const r = results.leveling!;
    if (r.lab !== 'leveling') throw new Error('lab');
    const m = buildReportModel(r, 'lev', pred('leveling', { pos1RollDeg: 10, pos1PitchDeg: 0 }));
    expect(tableIds(m)).toEqual(['leveling-angles', 'paper-leveling']);
    const t = m.sections[0].tables[0];
    expect(t.rows).toHaveLength(2 * r.value.steps.length);
    expect(t.rows[0][0]).toBe('pos1 φ');
    expect(t.head).toContain('Cal. (°)'); // compensated with the simulated truth
    const pos1 = r.value.steps.find((s) => s.label === 'pos1')!;
    expect(m.predictions.map((p) => p.id)).toEqual(['leveling-roll', 'leveling-pitch']);
    expect(m.predictions[0].verdict).toBe(`off by ${Math.abs(pos1.raw.rollDeg - 10).toFixed(2)}°`);
    expect(m.csvFiles[0].text.split('\n')[0].startsWith('position,samples')).toBe(true);
    expect(m.plots.map((p) => p.key)).toEqual(['leveling-acc']);
  });
});

describe('report model: allan', () => {
  it('has an accelerometer and a gyroscope coefficient table, two plots, the curves and coefficients CSVs', () => {
    const r = results.allan!;
    if (r.lab !== 'allan') throw new Error('lab');
    const m = buildReportModel(r, 'static 10 min', pred('allan', { shortTau: 'white_noise' }));
    expect(tableIds(m)).toEqual(['allan-acc', 'allan-gyro', 'paper-allan-acc-n', 'paper-allan-acc-b', 'paper-allan-gyro-n', 'paper-allan-gyro-b']);
    const acc = m.sections[0].tables[0];
    expect(acc.rows.length).toBeGreaterThan(0);
    expect(acc.rows.every((row) => ['x', 'y', 'z'].includes(row[0]))).toBe(true);
    expect(acc.textCols).toBe(2); // axis and term are text
    const white = acc.rows.find((row) => row[1].startsWith('White noise'))!;
    expect(white[2]).toMatch(/^\d+\.\d+ ± [\d.]+(e-\d+)? m\/s\/√h$/); // the screen's digits (coef-table.ts): 3 and 2 significant
    expect(m.plots.map((p) => p.key)).toEqual(['allan-acc', 'allan-gyro']);
    expect(m.csvFiles.map((f) => f.name)).toEqual(['allan-static_10_min-curves.csv', 'allan-static_10_min-coefficients.csv']);
    expect(m.csvFiles[0].text.startsWith('tau_s,acc_x_adev_mps2')).toBe(true);
    expect(m.predictions.map((p) => p.id)).toEqual(['allan-acc', 'allan-gyro']);
    expect(m.predictions[0].predicted).toBe('White noise N (angle / velocity random walk)');
  });
});

describe('session metadata rows', () => {
  it('show rate, quantization, duration and gaps from the summary', () => {
    const summary = summarizeRecording(driftRec);
    const rows = Object.fromEntries(sessionRows(summary));
    expect(rows['Sample rate']).toBe(`${summary.sample_rate_hz.toFixed(2)} Hz (jitter ${summary.jitter_ms.toFixed(2)} ms)`);
    expect(Math.abs(summary.sample_rate_hz - 60)).toBeLessThan(0.5); // 60 Hz events with simulated browser jitter
    expect(rows.Duration).toBe(`${summary.duration_s.toFixed(1)} s`);
    expect(rows.Gaps).toBe('none');
    expect(rows['Quantization, accelerometer x, y, z']).toBe('0.0098 m/s²'); // Table 1: 1 mg per digit, said once
    const chrome = { ...summary, quantization: { ...summary.quantization, gyro_x_dps: { step: 0.1, on_grid_fraction: 1, distinct_values: 9 }, gyro_y_dps: { step: 0.1, on_grid_fraction: 1, distinct_values: 9 } } };
    expect(Object.fromEntries(sessionRows(chrome))['Quantization, gyroscope x, y, z']).toBe('0.10 °/s, 0.070 °/s'); // z keeps Table 1's 0.07 °/s
    const gappy = { ...summary, gaps: [{ start_s: 10, end_s: 12.5, duration_s: 2.5, reason: 'hidden' }] };
    expect(Object.fromEntries(sessionRows(gappy)).Gaps).toBe('10.0–12.5 s (hidden)');
  });
});

describe('helpers', () => {
  it('signedVerdict: sign and ratio', () => {
    expect(signedVerdict(100, 250)).toBe('sign right; 2.50× your value');
    expect(signedVerdict(-100, 50)).toBe('sign wrong; 0.50× your value');
    expect(signedVerdict(0, 5)).toBe('sign wrong');
    expect(signedVerdict(3, NaN)).toBe('—');
    expect(withSd(0.126134, 0.00041)).toBe('0.12613 ± 0.00041');
    expect(withSd(135.53, 14.2)).toBe('136 ± 14');
    expect(withSd(2.5, 0)).toBe('2.500');
    expect(withSd(NaN, 1)).toBe('—');
    expect(fileStem('drift', 'Drift test: 120 s still')).toBe('drift-Drift_test_120_s_still');
    expect(fileStem('allan', '')).toBe('allan-session');
  });

  it('zipReport: every entry comes back, PNGs stored, duplicate names kept apart', () => {
    const png = new Uint8Array([0x89, 0x50, 0x4e, 0x47, 1, 2, 3]);
    const zip = zipReport([{ name: 'a.csv', data: 'x,y\n1,2\n' }, { name: 'a.csv', data: 'second' }, { name: 'p.png', data: png }, { name: 'report.html', data: '<p>中文</p>' }]);
    const files = unzipSync(zip);
    expect(Object.keys(files).sort()).toEqual(['a-2.csv', 'a.csv', 'p.png', 'report.html']);
    expect(strFromU8(files['a.csv'])).toBe('x,y\n1,2\n');
    expect(strFromU8(files['a-2.csv'])).toBe('second');
    expect(Array.from(files['p.png'])).toEqual(Array.from(png));
    expect(strFromU8(files['report.html'])).toBe('<p>中文</p>');
  });
});
