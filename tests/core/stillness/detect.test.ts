import { describe, expect, it } from 'vitest';
import type { Recording } from '../../../src/core/recording/recording.ts';
import { HANDLED_MOTION_S } from '../../../src/core/sim/scenarios.ts';
import { browserTimingOptions, simulateScenario } from '../../../src/core/sim/simulate.ts';
import { movedText } from '../../../src/core/stillness/describe.ts';
import { createRng } from '../../../src/core/random/seeded.ts';
import { detectStillness, longestStillWithin, movingWithin, STILLNESS_LIMITS, type StillnessReport } from '../../../src/core/stillness/detect.ts';

const expectStill = (r: StillnessReport, rec: Recording) => {
  expect(r.moving).toEqual([]);
  expect(r.movingWindows).toBe(0);
  expect(r.stillFraction).toBe(1);
  expect(r.longestStill).toEqual({ startS: rec.timeS[0], endS: rec.timeS[rec.timeS.length - 1] });
};

describe('still records: no false alarm over hours', () => {
  it('iPhone 4 preset, 2 h, browser timing (late frames, jitter)', () => {
    const { recording } = simulateScenario('static', { preset: 'iphone4-paper', seed: 11, durationS: 7200, ...browserTimingOptions(60, false) });
    const r = detectStillness(recording);
    expectStill(r, recording);
    // the paper's iPhone 4 (Table 5: b_x = 13 °/h = 0.0036 °/s, y to north so x sees no Earth rate)
    // is found within ±0.005 °/s (2 h of 0.26 °/s per-sample noise, the 0.07 °/s rounding), not taken for motion
    expect(r.gyroBiasDps[0]).toBeCloseTo(13 / 3600, 2);
    expect(r.thresholds.gyroSdDps).toBeGreaterThan(4 * 0.3); // from its own noise (√3 · 0.0262·√100 ≈ 0.45 °/s)
  });

  it("current phone in Chrome (0.1 m/s², 0.1 °/s rounding), 2 h: the rounding floors hold", () => {
    const { recording } = simulateScenario('static', { preset: 'current-phone-chrome', seed: 12, durationS: 7200, jitterStdS: 0.0005, timestampResolutionS: 1e-4 });
    const r = detectStillness(recording);
    expectStill(r, recording);
    expect(r.thresholds.accSdMps2).toBeCloseTo(STILLNESS_LIMITS.roundingFloor * 0.1, 9);
  });

  it('current phone, 1 h, standing on its edge (x up)', () => {
    const { recording } = simulateScenario('static', { preset: 'current-phone', seed: 13, durationS: 3600, pose: 'x_up' });
    expectStill(detectStillness(recording), recording);
  });

  it('an ideal (noise-free) sensor: the thresholds are the floors, nothing moves', () => {
    const { recording } = simulateScenario('static', { preset: 'ideal', seed: 1, durationS: 120 });
    const r = detectStillness(recording);
    expectStill(r, recording);
    expect(r.thresholds.gyroSdDps).toBe(STILLNESS_LIMITS.gyroSd.floor);
    expect(r.thresholds.accSdMps2).toBe(STILLNESS_LIMITS.accSd.floor);
    // the documented floors (docs/stillness.md), as numbers, not read back from the code
    expect([r.thresholds.gyroSdDps, r.thresholds.gyroRateDps, r.thresholds.accSdMps2, r.thresholds.accStepMps2]).toEqual([0.2, 0.3, 0.08, 0.1]);
  });

  it('the poses of a leveling session are still, the moves between them are not', () => {
    const { recording } = simulateScenario('leveling', { preset: 'current-phone-chrome', seed: 5, holdS: 20 });
    const r = detectStillness(recording);
    for (const s of recording.steps) expect(movingWithin(r, s.startS, s.endS), s.label).toEqual([]);
    expect(r.moving.length).toBe(recording.steps.length - 1);
  });
});

describe('a handled phone (turned and tilted at 100–280 °/s)', () => {
  for (const preset of ['iphone4-paper', 'current-phone-chrome']) {
    it(`${preset}: one moving span where it was handled, with its peak rate`, () => {
      const { recording } = simulateScenario('handled', { preset, seed: 21, stillBeforeS: 10, stillAfterS: 20 });
      const r = detectStillness(recording);
      expect(r.moving).toHaveLength(1);
      const m = r.moving[0];
      expect(m.startS).toBeGreaterThanOrEqual(9.5);
      expect(m.startS).toBeLessThanOrEqual(10.3);
      expect(m.endS).toBeGreaterThanOrEqual(10 + HANDLED_MOTION_S - 0.4);
      expect(m.endS).toBeLessThanOrEqual(10 + HANDLED_MOTION_S + 0.5);
      expect(m.peakGyroDps).toBeGreaterThan(250);
      expect(m.peakGyroDps).toBeLessThan(300);
      expect(r.longestStill!.startS).toBeGreaterThan(m.endS);
      expect(r.longestStill!.endS).toBe(recording.timeS[recording.timeS.length - 1]);
      expect(r.stillFraction).toBeGreaterThan(0.75);
      expect(r.stillFraction).toBeLessThan(0.85);
      expect(movingWithin(r, 20, 35)).toEqual([]);
      expect(movingWithin(r, 0, 12)).toHaveLength(1);
      expect(longestStillWithin(r, 0, 12)).toEqual({ startS: recording.timeS[0], endS: m.startS - 0.5 });
      expect(movedText(r.moving).text).toMatch(/^the phone moved between 10\.\d s and 1[67]\.\d s \(up to 2\d\d °\/s\)$/);
    });
  }
});

describe('slow and brief motion', () => {
  it('a slow tilt (10° over 20 s, ≤ 1 °/s) is seen', () => {
    const { recording } = simulateScenario('custom', {
      preset: 'iphone4-paper',
      seed: 31,
      items: [{ pose: 'z_up', transitionS: 0, holdS: 20 }, { pose: { rollDeg: 10, pitchDeg: 0, headingDeg: 0 }, transitionS: 20, holdS: 20 }],
    });
    const r = detectStillness(recording);
    expect(r.moving.length).toBeGreaterThanOrEqual(1);
    const first = r.moving[0];
    const last = r.moving[r.moving.length - 1];
    expect(first.startS).toBeGreaterThan(19);
    expect(first.startS).toBeLessThan(25);
    expect(last.endS).toBeGreaterThan(35);
    expect(last.endS).toBeLessThan(41);
    expect(first.peakGyroDps).toBeLessThan(3);
  });

  it('a brief knock (0.1 s of 3 m/s² on x, a translation no gyro sees) is one short span', () => {
    for (const preset of ['iphone4-paper', 'current-phone-chrome']) {
      const { recording } = simulateScenario('static', { preset, seed: 41, durationS: 60 });
      const t = recording.timeS;
      for (let i = 0; i < t.length; i++) if (t[i] >= 30 && t[i] < 30.1) recording.accMps2[0][i] += 3;
      const r = detectStillness(recording);
      expect(r.moving, preset).toHaveLength(1);
      const m = r.moving[0];
      expect(m.startS).toBeLessThanOrEqual(30.02);
      expect(m.endS).toBeGreaterThanOrEqual(30.08);
      expect(m.endS - m.startS).toBeLessThan(1.2);
      expect(m.peakAccDevMps2).toBeGreaterThan(2.5); // the force vector moved by the 3 m/s² knock
    }
  });

  it('a quick small turn (5° in 0.3 s) is seen', () => {
    const { recording } = simulateScenario('custom', {
      preset: 'current-phone-chrome',
      seed: 51,
      items: [{ pose: 'z_up', transitionS: 0, holdS: 20 }, { turnDeg: 5, durationS: 0.3 }, { holdS: 20 }],
    });
    const r = detectStillness(recording);
    expect(r.moving).toHaveLength(1);
    expect(r.moving[0].startS).toBeGreaterThan(19.5);
    expect(r.moving[0].endS).toBeLessThan(21);
    expect(r.moving[0].peakGyroDps).toBeGreaterThan(20);
  });

  it('a pose changed during a hole in the data is motion', () => {
    const { recording } = simulateScenario('custom', {
      preset: 'current-phone',
      seed: 61,
      items: [{ pose: 'z_up', transitionS: 0, holdS: 20 }, { pose: { rollDeg: 20, pitchDeg: 0, headingDeg: 0 }, transitionS: 4, holdS: 20 }],
    });
    // cut the samples of the transition out (as a hidden page would)
    const keep = Array.from(recording.timeS, (t, i) => [t, i] as const).filter(([t]) => t < 19.5 || t > 24.5).map(([, i]) => i);
    const pick = (c: Float64Array | Float32Array) => Float64Array.from(keep, (i) => c[i]);
    const cut: Recording = {
      ...recording,
      timeS: pick(recording.timeS),
      accMps2: recording.accMps2.map(pick) as Recording['accMps2'],
      gyroDps: recording.gyroDps.map(pick) as Recording['gyroDps'],
    };
    const r = detectStillness(cut);
    expect(r.moving).toHaveLength(1);
    expect(r.moving[0].startS).toBeGreaterThanOrEqual(24);
    expect(r.moving[0].endS).toBeLessThanOrEqual(26);
  });
});

describe('edge cases', () => {
  it('an empty and a tiny recording', () => {
    const empty: Recording = { timeS: new Float64Array(0), accMps2: [new Float64Array(0), new Float64Array(0), new Float64Array(0)], gyroDps: [new Float64Array(0), new Float64Array(0), new Float64Array(0)], steps: [], gaps: [], meta: { sourceFormat: 'simulated' } };
    const r = detectStillness(empty);
    expect(r.moving).toEqual([]);
    expect(r.longestStill).toBeNull();
    const { recording } = simulateScenario('static', { preset: 'iphone4-paper', seed: 1, durationS: 0.5 });
    expect(detectStillness(recording).moving).toEqual([]);
  });

  it('several spans: the sentence names three and counts the rest', () => {
    const span = (a: number) => ({ startS: a, endS: a + 1, peakGyroDps: 123.4, peakAccDevMps2: 0 });
    const text = movedText([span(1), span(5), span(9), span(13), span(17)]).text;
    expect(text).toBe('the phone moved 5 times: between 1.0 s and 2.0 s (up to 123 °/s), between 5.0 s and 6.0 s (up to 123 °/s), between 9.0 s and 10.0 s (up to 123 °/s) and 2 more time(s)');
  });
});

describe('thresholds from the sensor\'s own noise (hand-derived)', () => {
  it('white gyro noise σ = 0.05 °/s per axis at 100 Hz: sG threshold = 4 × the quiet quarter\'s √3·σ', () => {
    const n = 60_000; // 10 min
    const rng = createRng(77);
    const timeS = Float64Array.from({ length: n }, (_, i) => i / 100);
    const noise = (sd: number, mean = 0) => Float64Array.from({ length: n }, () => mean + sd * rng.normal());
    const rec: Recording = {
      timeS, accMps2: [noise(0.005), noise(0.005), noise(0.005, 9.8)], gyroDps: [noise(0.05), noise(0.05), noise(0.05)],
      steps: [], gaps: [], meta: { sourceFormat: 'simulated' },
    };
    const r = detectStillness(rec);
    // window SD of three axes √3·σ = 0.0866 °/s, known to ±4 % per 1-s window (3 × 99 dof);
    // the quiet quarter's median (the 12.5 % quantile, −1.15 SD) ≈ 0.0826: 4 × that = 0.330
    expect(r.thresholds.gyroSdDps).toBeGreaterThan(0.31);
    expect(r.thresholds.gyroSdDps).toBeLessThan(0.35);
    expect(r.noise.gyroSdDps).toBeCloseTo(0.0826, 2);
    expect(r.moving).toEqual([]);
  });
});
