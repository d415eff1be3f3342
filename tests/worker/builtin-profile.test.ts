import 'fake-indexeddb/auto';
import { describe, expect, it } from 'vitest';
import { runDrift } from '../../src/core/ins/drift.ts';
import { PAPER_PROFILE_ID, paperProfile } from '../../src/core/paper/paper-units.ts';
import { exampleSessions } from '../../src/core/sim/examples.ts';
import { profileById } from '../../src/worker/profiles.ts';

describe('the built-in profile "iPhone 4 (the paper\'s Tables 4 and 5)"', () => {
  it('is resolved by its id like a stored one, without gravity (the lab\'s is used)', async () => {
    const p = await profileById(PAPER_PROFILE_ID);
    expect(p).toEqual(paperProfile());
    expect(p!.gravity).toBeUndefined();
    expect(p!.accel.bias[2]).toBeCloseTo(0.08066, 12); // Table 4: b_z = 8066 mGal
  });

  it('on the paper\'s drift example (2 min, attitude from the level platform): raw > 500 m and > 10 m/s, compensated ≥ 5× smaller', () => {
    const ex = exampleSessions().find((e) => e.id === 'paper-drift')!;
    const { recording, truth } = ex.generate();
    const [rollDeg, pitchDeg, headingDeg] = truth.scenario.attitude_deg;
    const o = { latDeg: truth.scenario.lat_deg, heightM: truth.scenario.height_m, attitude: { rollDeg, pitchDeg, headingDeg } };
    const raw = runDrift(recording, o).table.at(-1)!;
    const comp = runDrift(recording, { ...o, profile: paperProfile() }).table.at(-1)!;
    expect(raw.t_s).toBe(120);
    // ½·(m_xz·g + b_x)·t² ≈ 1350 m (tests/cli/paper.test.ts); measured 1269 m, 20.1 m/s
    expect(raw.horizontal_m).toBeGreaterThan(500);
    expect(raw.horizontal_speed_mps).toBeGreaterThan(10);
    // what is left is the white noise (ARW 1.57–2.05 °/√h: ~160 m per axis): one draw, 220 m here
    expect(comp.horizontal_m).toBeLessThan(raw.horizontal_m / 5);
  });
});
