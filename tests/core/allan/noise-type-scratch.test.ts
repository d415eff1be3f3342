import { describe, expect, it } from 'vitest';
import { phaseFromRate } from '../../../src/core/allan/allan-deviation.ts';
import { ACF_SCRATCH_LENGTH, identifyNoiseTypeFromPhase } from '../../../src/core/allan/noise-type.ts';
import { createRng } from '../../../src/core/random/seeded.ts';

/**
 * allanConfidence hands identifyNoiseTypeFromPhase one scratch for all τ (issue 18); the noise
 * type must not depend on what an earlier τ left in it.
 */
describe('noise type with a reused scratch = with a fresh array', () => {
  it('white + random-walk rate, octave m 1 … 2^14, scratch full of an earlier τ and of NaN', () => {
    const rng = createRng(952);
    const n = 200_000;
    const y = new Float32Array(n);
    let walk = 0;
    for (let i = 0; i < n; i++) {
      walk += 2e-3 * rng.normal();
      y[i] = 0.1 + walk + rng.normal();
    }
    const x = phaseFromRate(y, 1, new Float64Array(n + 1));
    const scratch = new Float64Array(ACF_SCRATCH_LENGTH).fill(NaN);
    const alphas: number[] = [];
    let prevFresh: number | undefined;
    let prevReused: number | undefined;
    for (let m = 1; m <= 1 << 14; m *= 2) {
      const fresh = identifyNoiseTypeFromPhase(x, n, m, prevFresh);
      const reused = identifyNoiseTypeFromPhase(x, n, m, prevReused, scratch);
      expect(reused).toEqual(fresh);
      prevFresh = fresh?.alpha ?? prevFresh;
      prevReused = reused?.alpha ?? prevReused;
      alphas.push(fresh!.alpha);
    }
    // the case is no trivial one: white (α = 0) at short τ, random walk (α = −2) at long τ
    expect(alphas[0] + 0).toBe(0); // + 0: the ACF rounds −0.1 to −0
    expect(alphas[alphas.length - 1]).toBe(-2);
  });
});
