import { describe, expect, it } from 'vitest';
import { paperProfile, PAPER_TABLE3_SI, PAPER_RESOLUTION } from '../../../src/core/paper/paper-units.ts';
import { getPreset, IPHONE4_GYRO_B_DPH } from '../../../src/core/sim/presets.ts';
import { simulateScenario } from '../../../src/core/sim/simulate.ts';
import { createVirtualPhone } from '../../../src/core/sim/virtual-phone.ts';

describe('preset iphone4-paper: the paper\'s Tables 1, 3, 4, 5', () => {
  const { truth, recording } = simulateScenario('static', { preset: 'iphone4-paper', durationS: 1, seed: 3 });

  it('the truth is exactly the paper\'s profile (Tables 4/5 through paper-units.ts)', () => {
    const p = paperProfile();
    expect(truth.accel).toEqual(p.accel); // exact: the same conversion functions
    expect(truth.gyro).toEqual(p.gyro);
  });

  it('noise: Table 3 white noise (°/h/√Hz reading), accel B from Table 3, Table 1 resolution, 100 Hz', () => {
    truth.noise.accel.n.forEach((n, i) => expect(n).toBeCloseTo(PAPER_TABLE3_SI.accel.whiteNoiseMps2RootS[i], 15));
    truth.noise.gyro.n.forEach((n, i) => expect(n).toBeCloseTo([94.2, 106.3, 123.1][i] / 3600, 15));
    expect(truth.noise.accel.b).toEqual([2.5e-4, 3.0e-4, 3.5e-4]);
    truth.noise.gyro.b.forEach((b) => expect(b).toBeCloseTo(IPHONE4_GYRO_B_DPH / 3600, 15)); // our choice (no valley in 8 h)
    expect(truth.noise.accel.quant_step).toEqual([PAPER_RESOLUTION.accelMps2, PAPER_RESOLUTION.accelMps2, PAPER_RESOLUTION.accelMps2]);
    expect(truth.noise.gyro.quant_step).toEqual([0.07, 0.07, 0.07]);
    expect(truth.scenario.rate_hz).toBe(100);
    expect(recording.timeS.length).toBe(100);
    expect(truth.scenario.provenance).toMatch(/^Niu et al\. 2015, Tables 1, 3, 4, 5/);
  });

  it('the browser-like examples keep their explicit 60 Hz; other presets default to 60 Hz', () => {
    expect(simulateScenario('static', { preset: 'iphone4-paper', durationS: 1, rateHz: 60 }).truth.scenario.rate_hz).toBe(60);
    expect(simulateScenario('static', { preset: 'current-phone', durationS: 1 }).truth.scenario.rate_hz).toBe(60);
    expect(createVirtualPhone({ preset: 'iphone4-paper' }).rateHz).toBe(100);
  });

  it('the drift scenario carries the pose it simulates as scenario.attitude_deg [roll, pitch, heading]', () => {
    const d = simulateScenario('drift', { preset: 'ideal', durationS: 1 }).truth;
    // DRIFT_POSE (scenarios.ts): roll 0.4°, pitch −0.6°, heading 30°
    expect(d.scenario.attitude_deg[0]).toBeCloseTo(0.4, 10);
    expect(d.scenario.attitude_deg[1]).toBeCloseTo(-0.6, 10);
    expect(d.scenario.attitude_deg[2]).toBeCloseTo(30, 10);
    const lvl = simulateScenario('drift', { preset: 'ideal', durationS: 1, pose: { rollDeg: 0, pitchDeg: 0, headingDeg: 0 } }).truth;
    expect(lvl.scenario.attitude_deg.map((x) => Math.abs(x))).toEqual([0, 0, 0]);
  });
});

describe('switch-on bias (optional preset term)', () => {
  const preset = () => {
    const p = getPreset('iphone4-paper')!;
    p.accel.switchOnBiasMgal = [1000, 1000, 1000];
    p.gyro.switchOnBiasDph = [20, 20, 20];
    return p;
  };

  it('off by default: the truth is the tables, the offset zero', () => {
    const t = simulateScenario('static', { preset: 'iphone4-paper', durationS: 0.1, seed: 9 }).truth;
    expect(t.noise.accel.switch_on_sigma).toEqual([0, 0, 0]);
    expect(t.noise.accel.switch_on_offset).toEqual([0, 0, 0]);
  });

  it('drawn once per session from the seed, added to the truth bias; another seed, another bias; noise unchanged', () => {
    const a = simulateScenario('static', { preset: preset(), durationS: 1, seed: 1 });
    const a2 = simulateScenario('static', { preset: preset(), durationS: 1, seed: 1 });
    const b = simulateScenario('static', { preset: preset(), durationS: 1, seed: 2 });
    const off = simulateScenario('static', { preset: 'iphone4-paper', durationS: 1, seed: 1 });
    expect(a.truth.accel.bias).toEqual(a2.truth.accel.bias);
    const base = paperProfile();
    for (let i = 0; i < 3; i++) {
      expect(a.truth.accel.bias[i]).toBeCloseTo(base.accel.bias[i] + a.truth.noise.accel.switch_on_offset[i], 15);
      expect(a.truth.gyro.bias[i]).toBeCloseTo(base.gyro.bias[i] + a.truth.noise.gyro.switch_on_offset[i], 15);
      expect(a.truth.accel.bias[i]).not.toBe(b.truth.accel.bias[i]);
      // a 1σ = 0.01 m/s² draw: within 5σ (a seeded draw; 5σ fails with probability 6e-7)
      expect(Math.abs(a.truth.noise.accel.switch_on_offset[i])).toBeLessThan(0.05);
      expect(a.truth.noise.accel.switch_on_offset[i]).not.toBe(0);
    }
    // its own random stream: the samples differ from the term-off session by the offset only
    // (up to the 1 mg rounding, which can move a sample by one step)
    const d = Array.from(a.recording.accMps2[0], (v, k) => v - off.recording.accMps2[0][k]);
    const mean = d.reduce((s, v) => s + v, 0) / d.length;
    expect(Math.abs(mean - a.truth.noise.accel.switch_on_offset[0])).toBeLessThan(PAPER_RESOLUTION.accelMps2);
  });
});
