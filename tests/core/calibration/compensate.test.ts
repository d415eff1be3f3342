import { describe, expect, it } from 'vitest';
import { compensateColumns } from '../../../src/core/calibration/compensate.ts';
import type { SensorErrorModel } from '../../../src/core/calibration/profile.ts';

describe('compensation f = M⁻¹ (f̂ − b) (Niu et al. 2015, eq. 8–9), hand-worked', () => {
  it('undoes f̂ = M f + b for a matrix with scale factors and a non-orthogonality', () => {
    // M = [[1.01, 0.002, 0], [0, 0.99, 0], [0, 0, 1]], b = (0.1, −0.2, 0.3); f = (1, 2, 9.8)
    // f̂ = (1.01 + 0.004 + 0.1, 1.98 − 0.2, 9.8 + 0.3) = (1.114, 1.78, 10.1)
    const model = { bias: [0.1, -0.2, 0.3], matrix: [[1.01, 0.002, 0], [0, 0.99, 0], [0, 0, 1]] } as unknown as SensorErrorModel;
    const [x, y, z] = compensateColumns([Float64Array.of(1.114), Float64Array.of(1.78), Float64Array.of(10.1)], model);
    expect(x[0]).toBeCloseTo(1, 12);
    expect(y[0]).toBeCloseTo(2, 12);
    expect(z[0]).toBeCloseTo(9.8, 12);
  });
});
