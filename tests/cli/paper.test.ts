import { spawnSync } from 'node:child_process';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { runDrift } from '../../src/core/ins/drift.ts';
import { PAPER_CONDITIONS } from '../../src/core/paper/niu2015.ts';
import { paperProfile, PAPER_TABLE3_SI } from '../../src/core/paper/paper-units.ts';
import { simulateScenario } from '../../src/core/sim/simulate.ts';

/**
 * Issue 13's acceptance on the CLI: the paper's iPhone 4 (preset iphone4-paper) in the paper's
 * Allan and drift experiments. Expected numbers come from the paper's tables, never from the code.
 */
const root = join(__dirname, '../..');
const cli = (...args: string[]) => spawnSync('node', ['scripts/cli.mjs', ...args], { cwd: root, encoding: 'utf8', maxBuffer: 64 << 20 });
const LAT = String(PAPER_CONDITIONS.latDeg);
let dir = '';

beforeAll(() => {
  dir = mkdtempSync(join(tmpdir(), 'paper-cli-'));
});

describe('simulate --preset iphone4-paper: the truth JSON is the tables', () => {
  it('Tables 4/5 exactly, Table 3 noise, Table 1 rounding, 100 Hz by default, the drift pose', () => {
    const r = cli('simulate', 'drift', '--preset', 'iphone4-paper', '--duration', '2', '--lat', LAT, '--out', join(dir, 'd2.csv'));
    expect(r.status, r.stderr).toBe(0);
    const t = JSON.parse(r.stdout);
    const p = paperProfile();
    expect(t.accel).toEqual(p.accel); // JSON keeps doubles exactly
    expect(t.gyro).toEqual(p.gyro);
    expect(t.accel.matrix[0][2]).toBe(0.016914); // m_xz 16 914 ppm
    expect(t.gyro.bias[2]).toBeCloseTo(-25 / 3600, 15); // −25 °/h
    expect(t.accel.bias[2]).toBeCloseTo(0.08066, 15); // 8066 mGal
    expect(t.noise.gyro.n[0]).toBeCloseTo(94.2 / 3600, 15);
    expect(t.noise.accel.b).toEqual([2.5e-4, 3.0e-4, 3.5e-4]);
    expect(t.noise.gyro.quant_step).toEqual([0.07, 0.07, 0.07]);
    expect(t.noise.accel.quant_step[0]).toBeCloseTo(0.00980665, 15);
    expect(t.scenario.rate_hz).toBe(100);
    expect(t.scenario.provenance).toMatch(/^Niu et al\. 2015, Tables 1, 3, 4, 5/);
    expect(t.scenario.attitude_deg).toHaveLength(3);
  });
});

describe("the paper's Allan test: 8 h static at 100 Hz", () => {
  // 2.88 M samples: simulate ≈ 10 s, allan ≈ 5–10 s on a shared 2-core machine
  it('recovers Table 3: white noise within 5 % on six axes, accelerometer B within 40 %, no gyro valley', () => {
    const csv = join(dir, 'allan8h.csv');
    const s = cli('simulate', 'static', '--preset', 'iphone4-paper', '--duration', '28800', '--rate', '100', '--lat', LAT, '--out', csv);
    expect(s.status, s.stderr).toBe(0);
    const r = cli('allan', csv, '--json');
    expect(r.status, r.stderr).toBe(0);
    const j = JSON.parse(r.stdout);
    const N = [...PAPER_TABLE3_SI.accel.whiteNoiseMps2RootS, ...PAPER_TABLE3_SI.gyro.whiteNoiseDpsRootS];
    ['acc_x', 'acc_y', 'acc_z', 'gyro_x', 'gyro_y', 'gyro_z'].forEach((ax, i) => {
      // 5 %: the bound. 8 h pin N to < 0.5 %; rounding to 1 mg adds +1.6 % on acc_x (q²/12 per sample)
      const n = j.axes[ax].coefficients.white_noise.value;
      expect(Math.abs(n / N[i] - 1), ax).toBeLessThan(0.05);
    });
    ['acc_x', 'acc_y', 'acc_z'].forEach((ax, i) => {
      const B = PAPER_TABLE3_SI.accel.biasInstabilityMps2[i];
      const a = j.axes[ax];
      // 40 %: the bound. The valley bottom lies ≈ 17 % above 0.664·B (white and random walk
      // add to it) and one long-τ point scatters by ≈ ±20 %; the five-term fit separates the terms
      const readings = [a.coefficients.bias_instability?.value, a.valley_reading?.value, a.fit.bias_instability?.value].filter((v) => typeof v === 'number');
      expect(readings.length, ax).toBeGreaterThan(0);
      expect(Math.min(...readings.map((v: number) => Math.abs(v / B - 1))), ax).toBeLessThan(0.4);
      expect(a.valley_reading, ax).not.toBeNull(); // the paper read the accelerometer at its valley bottoms
      expect(Math.abs(a.valley_reading.value / B - 1), ax).toBeLessThan(0.4);
    });
    for (const ax of ['gyro_x', 'gyro_y', 'gyro_z']) {
      expect(j.axes[ax].coefficients.bias_instability, ax).toBeNull(); // "no valley bottom"
      expect(j.axes[ax].valley_reading, ax).toBeNull();
      expect(j.axes[ax].valley_missing.text).toMatch(/needs a longer record, at least \d+ h/);
      expect(j.axes[ax].valley_missing.minimum_s).toBeGreaterThan(28800);
    }
  }, 120_000);
});

describe("the paper's drift test: 120 s static, Tables 4/5, raw vs compensated with the truth", () => {
  const att = (t: { scenario: { attitude_deg: number[] } }) => t.scenario.attitude_deg;

  it('CLI, the example seed: raw > 500 m and > 10 m/s after 120 s; compensated with the truth ≥ 5× smaller', () => {
    // Seed 6: the compensated drift is noise (ARW, below), so one seed is a draw; 7 of seeds 1–12
    // give ≥ 5× (the ensemble test below states the median). The raw numbers hold for every seed.
    const csv = join(dir, 'drift.csv');
    const s = cli('simulate', 'drift', '--preset', 'iphone4-paper', '--duration', '120', '--seed', '6', '--lat', LAT, '--out', csv);
    expect(s.status, s.stderr).toBe(0);
    const truth = JSON.parse(s.stdout);
    const prof = join(dir, 'truth.json');
    writeFileSync(prof, JSON.stringify(truth));
    const a = att(truth).join(',');
    const raw = JSON.parse(cli('drift', csv, '--lat', LAT, '--attitude', a, '--json').stdout);
    const comp = JSON.parse(cli('drift', csv, '--lat', LAT, '--attitude', a, '--calibration', prof, '--json').stdout);
    const at = (r: { table: { t_s: number; horizontal_m: number; horizontal_speed_mps: number }[] }) => r.table.find((x) => x.t_s === 120)!;
    expect(at(raw).horizontal_m).toBeGreaterThan(500);
    expect(at(raw).horizontal_speed_mps).toBeGreaterThan(10);
    expect(at(raw).horizontal_m / at(comp).horizontal_m).toBeGreaterThanOrEqual(5);
    // and a profile typed in from the paper (no gravity field) is accepted for compensation
    const typed = join(dir, 'paper-profile.json');
    writeFileSync(typed, JSON.stringify(paperProfile()));
    const p = cli('drift', csv, '--lat', LAT, '--attitude', a, '--calibration', typed, '--json');
    expect(p.status, p.stderr).toBe(0);
    expect(JSON.parse(p.stdout).compensated).toBe(true);
  }, 60_000);

  it('for the physical reason: raw ≈ ½·(m_xz·g + b_x)·t² (mostly m_xz·g); compensated ≈ angle random walk, not tuning', () => {
    const g = 9.793; // WGS-84 at 30.53° N (the CLI's gravity, to 1e-4)
    const p = paperProfile();
    // near level (roll 0.4°, pitch −0.6°): f ≈ (0, 0, g); the error in x is m_xz·g + b_x, in y m_yz·g + b_y
    const ax = p.accel.matrix[0][2] * g + p.accel.bias[0]; // 0.1656 + 0.0206 = 0.1863 m/s²
    const ay = p.accel.matrix[1][2] * g + p.accel.bias[1]; // −0.0290 + 0.0042 = −0.0248 m/s²
    const accM = 0.5 * Math.hypot(ax, ay) * 120 ** 2; // ≈ 1353 m
    expect((p.accel.matrix[0][2] * g) / Math.hypot(ax, ay)).toBeGreaterThan(0.85); // m_xz·g carries 88 %
    // gyro bias x 13 °/h tilts the platform: (1/6)·g·b_g·t³ ≈ 178 m, roughly across it
    const gyroM = (g * ((13 / 3600) * Math.PI) / 180 * 120 ** 3) / 6;
    const expectedRawM = Math.hypot(accM, gyroM); // ≈ 1365 m
    // What compensation with a perfect profile leaves: angle random walk N = 94.2 °/h/√Hz
    // = 4.57e-4 rad/√s tilts by N·√t and drifts σ = g·N·t^2.5/√20 ≈ 158 m per horizontal axis
    // (Rayleigh median ≈ 186 m), velocity σ = g·N·t^1.5/√3 ≈ 3.4 m/s: the paper's 100–200 m and < 5 m/s
    const nRad = ((94.2 / 3600) * Math.PI) / 180;
    const arwM = (g * nRad * 120 ** 2.5) / Math.sqrt(20);
    const raws: number[] = [];
    const comps: number[] = [];
    for (let seed = 1; seed <= 12; seed++) {
      const { recording, truth } = simulateScenario('drift', { preset: 'iphone4-paper', seed, durationS: 120, latDeg: PAPER_CONDITIONS.latDeg });
      const [rollDeg, pitchDeg, headingDeg] = att(truth);
      const o = { latDeg: PAPER_CONDITIONS.latDeg, heightM: 0, attitude: { rollDeg, pitchDeg, headingDeg }, tableTimesS: [120] };
      raws.push(runDrift(recording, o).table[0].horizontal_m);
      comps.push(runDrift(recording, { ...o, profile: truth }).table[0].horizontal_m);
    }
    const mean = (v: number[]) => v.reduce((s, x) => s + x, 0) / v.length;
    const median = (v: number[]) => [...v].sort((a, b) => a - b).reduce((m, x, i, s) => (i === (s.length >> 1) ? (x + s[i - 1]) / 2 : m), 0);
    // 15 %: the noise adds ±160 m per seed (±50 m on a mean of 12), the level approximation a few %
    expect(Math.abs(mean(raws) / expectedRawM - 1)).toBeLessThan(0.15);
    // compensated: the RMS horizontal error of two axes of σ = arwM is √2·arwM; a 12-seed RMS is
    // known to ±20 % (χ² with 24 dof), the coning/sculling and quantization a little more: 35 %
    const rms = Math.sqrt(mean(comps.map((c) => c * c)));
    expect(Math.abs(rms / (Math.SQRT2 * arwM) - 1)).toBeLessThan(0.35);
    expect(median(raws.map((r, i) => r / comps[i]))).toBeGreaterThanOrEqual(5);
  }, 60_000);
});
