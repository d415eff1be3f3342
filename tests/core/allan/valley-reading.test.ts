import { describe, expect, it } from 'vitest';
import { analyzeAllan } from '../../../src/core/allan/analyze.ts';
import { FLOOR_FACTOR } from '../../../src/core/allan/noise-terms.ts';
import type { Recording } from '../../../src/core/recording/recording.ts';
import { createRng } from '../../../src/core/random/seeded.ts';
import { createSensorErrors, idealSensorModel, type SensorModel } from '../../../src/core/sim/error-model.ts';
import { flickerModelAdev, type FlickerBand } from '../../../src/core/sim/flicker.ts';

/**
 * The paper's reading rule (noise-id.ts valleyReading): B = σ_min / 0.664 at the valley bottom.
 * Synthetic records from the simulator's own flicker model (sum of Gauss–Markov processes) with
 * known N, B and K, 8 h at 10 Hz (288 000 samples: the long-τ statistics of the paper's 8-h test,
 * cheap). Accelerometer axes: white + flicker + random walk (a valley); gyro axes: white only
 * (no valley).
 */
const RATE_HZ = 10;
const DURATION_S = 8 * 3600;
const BAND: FlickerBand = { minTauS: 1, maxTauS: 10000 };
const N = 0.01; // u·√s
const B = 0.001; // u: floor 0.664e-3, meets the white line at τc = (N/0.664B)² = 227 s
const K = FLOOR_FACTOR * B * Math.sqrt(3 / 2000); // random-walk line meets the floor at τ = 2000 s

function record(valley: SensorModel['noise'], white: SensorModel['noise'], seed: number): Recording {
  const n = RATE_HZ * DURATION_S;
  const timeS = new Float64Array(n);
  for (let k = 0; k < n; k++) timeS[k] = k / RATE_HZ;
  const cols = (noise: SensorModel['noise'], s: number) => {
    const gen = createSensorErrors({ ...idealSensorModel(), noise }, 1 / RATE_HZ, createRng(s), BAND);
    const c = [new Float64Array(n), new Float64Array(n), new Float64Array(n)] as [Float64Array, Float64Array, Float64Array];
    const out = new Float64Array(3);
    for (let k = 0; k < n; k++) {
      gen.apply(timeS[k], 0, 0, 0, out);
      c[0][k] = out[0];
      c[1][k] = out[1];
      c[2][k] = out[2];
    }
    return c;
  };
  return { timeS, accMps2: cols(valley, seed), gyroDps: cols(white, seed + 1), steps: [], gaps: [], meta: { sourceFormat: 'simulated' } };
}

const three = (v: number): [number, number, number] => [v, v, v];
const noise = (n: number, b: number, k: number): SensorModel['noise'] => ({
  whiteN: three(n),
  biasInstabilityB: three(b),
  rateRandomWalkK: three(k),
  rampR: three(0),
  quantStep: three(0),
});

/** The exact Allan deviation of the model, and its lowest value on a τ grid. */
const modelAdev = (tau: number) => Math.sqrt(N ** 2 / tau + flickerModelAdev(B, tau, BAND) ** 2 + (K ** 2 * tau) / 3);

describe("Allan: the paper's reading rule (valley bottom, σ_min / 0.664)", () => {
  const res = analyzeAllan(record(noise(N, B, K), noise(N, 0, 0), 11), { taus: 'octave' });

  it('a valley: B read at its bottom, as the exact model curve predicts, beside the slope-region and fit readings', () => {
    const taus = res.axes.acc_x.taus_s.filter((_, i) => res.axes.acc_x.reliable[i]);
    const modelMin = Math.min(...taus.map(modelAdev));
    // the model's own valley bottom lies above 0.664·B (white and random walk add to the floor)
    expect(modelMin / FLOOR_FACTOR / B).toBeGreaterThan(1.05);
    expect(modelMin / FLOOR_FACTOR / B).toBeLessThan(1.3);
    for (const ax of ['acc_x', 'acc_y', 'acc_z'] as const) {
      const a = res.axes[ax];
      const v = a.valley_reading!;
      expect(v, ax).not.toBeNull();
      expect(v.unit).toBe('m/s^2');
      expect(v.value).toBeCloseTo(v.adev_min / 0.6643, 4);
      expect(a.valley_missing).toBeNull();
      // σ_min scatters by the confidence of one long-τ point (≈ ±20 % at ~30 independent clusters),
      // and the minimum of noisy points is biased low: ±30 % of the model's bottom
      expect(Math.abs(v.adev_min / modelMin - 1), ax).toBeLessThan(0.3);
      // the bottom lies between the white-noise crossover and the random-walk crossover
      expect(v.tau_s).toBeGreaterThan(100);
      expect(v.tau_s).toBeLessThan(5000);
      // the paper's rule recovers B to within 40 %: the model's own bias (< 30 %) plus the scatter
      expect(Math.abs(v.value / B - 1), ax).toBeLessThan(0.4);
    }
  });

  it('no valley (white noise only, still falling): null, "needs a longer record" with the length the curve suggests', () => {
    for (const ax of ['gyro_x', 'gyro_y', 'gyro_z'] as const) {
      const a = res.axes[ax];
      expect(a.valley_reading, ax).toBeNull();
      const m = a.valley_missing!;
      expect(m.text.code).toBe('allan.noValley');
      expect(m.text.text).toMatch(/^no valley bottom: the paper's reading .* needs a longer record, at least \d+ h$/);
      // a floor below the lowest σ seen needs longer than this record (record-length.ts: ≥ 2× it)
      expect(m.minimum_s!).toBeGreaterThanOrEqual(2 * DURATION_S - 1);
      expect(m.recommended_s!).toBeGreaterThan(m.minimum_s!);
    }
  });
});
