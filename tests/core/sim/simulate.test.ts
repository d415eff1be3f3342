import { describe, expect, it } from 'vitest';
import { parseSessionCsv } from '../../../src/core/csv/session-csv-parse.ts';
import { sessionCsvText } from '../../../src/core/csv/session-csv-format.ts';
import { exampleSessions } from '../../../src/core/sim/examples.ts';
import { getPreset, PRESET_NAMES } from '../../../src/core/sim/presets.ts';
import { SIX_POSITION_POSES, TURN_LABELS } from '../../../src/core/sim/scenarios.ts';
import { simulateScenario } from '../../../src/core/sim/simulate.ts';
import { imuModelFromSpec } from '../../../src/core/sim/spec.ts';
import { createVirtualPhone } from '../../../src/core/sim/virtual-phone.ts';
import { analyzeTiming } from '../../../src/core/recording/timing.ts';

describe('reproducibility', () => {
  const opts = { preset: 'iphone4-paper', durationS: 20, jitterStdS: 0.0005, timestampResolutionS: 1e-4 };
  it('the same seed gives identical CSV bytes; another seed differs', () => {
    const a = sessionCsvText(simulateScenario('static', { ...opts, seed: 42 }).recording);
    const b = sessionCsvText(simulateScenario('static', { ...opts, seed: 42 }).recording);
    const c = sessionCsvText(simulateScenario('static', { ...opts, seed: 43 }).recording);
    expect(a).toBe(b);
    expect(a).not.toBe(c);
  });

  it('the CSV round-trips with its step labels', () => {
    const { recording } = simulateScenario('six-position', { preset: 'current-phone-chrome', seed: 1, holdS: 5 });
    const back = parseSessionCsv(sessionCsvText(recording));
    expect(back.steps.map((s) => s.label)).toEqual([...SIX_POSITION_POSES, ...TURN_LABELS]);
    expect(back.meta.extra?.preset).toBe('current-phone-chrome');
    expect(back.meta.sourceFormat).toBe('simulated');
  });
});

describe('presets', () => {
  it('converts paper units to base units', () => {
    // expected values worked by hand from the paper's Tables 3, 4, 5 (reference/paper/README.md)
    const m = imuModelFromSpec(getPreset('iphone4-paper')!);
    expect(m.gyro.noise.whiteN[0]).toBeCloseTo(0.0261667, 7); // Table 3: 94.2 °/h/√Hz ÷ 3600 = 0.02617 °/s·√s
    expect(m.accel.noise.whiteN[2]).toBeCloseTo(0.00213889, 8); // Table 3: 7.7 (m/s)/h/√Hz ÷ 3600
    expect(m.accel.noise.biasInstabilityB[1]).toBeCloseTo(3.0e-4, 15); // Table 3: 30 mGal
    expect(m.accel.bias[0]).toBeCloseTo(0.02061, 15); // Table 4: 2061 mGal
    expect(m.gyro.bias[2]).toBeCloseTo(-0.0069444, 7); // Table 5: −25 °/h
    expect(m.accel.matrix[0][0]).toBeCloseTo(1.01403, 15); // Table 4: s_x 14 030 ppm
    expect(m.accel.matrix[0][2]).toBeCloseTo(0.016914, 15); // Table 4: m_xz 16 914 ppm (row x = output)
    expect(m.gyro.matrix[2][0]).toBeCloseTo(-0.016546, 15); // Table 5: m_zx −16 546 ppm
    expect(m.accel.noise.quantStep[0]).toBeCloseTo(0.00980665, 15); // Table 1: 1 mg per digit
    expect(m.gyro.noise.quantStep[0]).toBe(0.07); // Table 1: 0.07 °/s per digit
  });

  it('every preset says where its numbers come from and how units were read', () => {
    for (const n of PRESET_NAMES) {
      const p = getPreset(n)!;
      expect(p.provenance.length).toBeGreaterThan(20);
      expect(p.unitsNote).toMatch(/mGal/);
    }
    expect(getPreset('iphone4-paper')!.provenance).toMatch(/^Niu et al\. 2015, Tables 1, 3, 4, 5/);
    expect(getPreset('iphone4-paper')!.provenance).not.toMatch(/not verified/);
    expect(getPreset('iphone4-paper')!.rateHz).toBe(100); // the paper's logging app
  });

  it('getPreset returns an editable copy; unknown names are rejected', () => {
    const p = getPreset('ideal')!;
    p.gyro.biasDph[0] = 99;
    expect(getPreset('ideal')!.gyro.biasDph[0]).toBe(0);
    expect(() => simulateScenario('static', { preset: 'nope' })).toThrow(/one of: iphone4-paper/);
  });
});

describe('virtual phone', () => {
  it('streams the same samples as the batch static scenario (shared pipeline)', () => {
    const batch = simulateScenario('static', { preset: 'iphone4-paper', seed: 5, durationS: 2, rateHz: 60 }).recording;
    const phone = createVirtualPhone({ preset: 'iphone4-paper', seed: 5, rateHz: 60 });
    const a = phone.next(60);
    const b = phone.until(119 / 60);
    expect(b.timeS.length).toBe(60);
    const acc = [...a.accMps2[2], ...b.accMps2[2]];
    expect(acc).toEqual([...batch.accMps2[2]]);
  });

  it('poses and turns: set x_up, then a 90° turn shows up on gyro x', () => {
    const phone = createVirtualPhone({ preset: 'ideal', latDeg: 0, rateHz: 100 });
    const w = phone.setPose('x_up', { transitionS: 1 });
    expect(w).toEqual({ startS: 0, endS: 1 });
    phone.until(1.5);
    const s = phone.sampleAt(1.5)!;
    expect(s).toBeNull(); // nothing new is due
    const still = phone.sampleAt(2)!;
    expect(still.accMps2[0]).toBeCloseTo(9.780325, 5);
    const turn = phone.startTurn(90, 2);
    expect(turn.startS).toBeCloseTo(2.01, 9);
    const c = phone.until(turn.endS + 0.5);
    const angle = c.gyroDps[0].reduce((a, v) => a + v / 100, 0);
    expect(angle).toBeCloseTo(90, 1); // rectangle rule at 100 Hz on a smooth profile
    expect(phone.truth().gravity).toBeCloseTo(9.7803253359, 9);
  });
});

describe('examples', () => {
  it('offers the four short sessions lazily, generated from the seed', () => {
    const ex = exampleSessions(7).filter((e) => e.group === 'short');
    expect(ex.map((e) => e.scenario)).toEqual(['static', 'six-position', 'leveling', 'drift']);
    expect(ex[0].approxSamples).toBe(7200 * 60);
    const drift = ex[3].generate();
    // 120 s of 60 Hz ticks, less the ones the browser-like late events coalesced
    const late = analyzeTiming(drift.recording.timeS).counts.missedFrames;
    expect(late).toBeGreaterThan(0);
    expect(drift.recording.timeS.length + late).toBe(120 * 60);
    expect(drift.recording.steps[0].label).toBe('drift');
    const lev = ex[2].generate();
    expect(lev.recording.steps.map((s) => s.label)).toEqual(['pos1', 'pos2', 'pos3', 'pos4', 'pos5', 'pos6']);
  });
});
