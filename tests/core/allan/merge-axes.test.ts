import { describe, expect, it } from 'vitest';
import { analyzeAllan, mergeAllanResults } from '../../../src/core/allan/analyze.ts';
import { AXIS_NAMES } from '../../../src/core/allan/merge.ts';
import type { CalibrationProfile } from '../../../src/core/calibration/profile.ts';
import { detectStillness } from '../../../src/core/stillness/detect.ts';
import { movableRecording } from '../../../src/worker/movable-recording.ts';
import { createRng } from '../../../src/core/random/seeded.ts';
import type { Recording } from '../../../src/core/recording/recording.ts';

describe('analysing axis subsets and merging them', () => {
  it('gives exactly the six-axis result (the worker runs acc and gyro on two threads)', () => {
    const rng = createRng(8);
    const n = 20_000;
    const col = (m: number) => Float64Array.from({ length: n }, () => m + 0.01 * rng.normal());
    const rec: Recording = {
      timeS: Float64Array.from({ length: n }, (_, i) => i / 100),
      accMps2: [col(0), col(0), col(9.8)], gyroDps: [col(0.1), col(0), col(0)],
      steps: [], gaps: [], meta: { sourceFormat: 'simulated' },
    };
    const whole = analyzeAllan(rec);
    const merged = mergeAllanResults([
      analyzeAllan(rec, { axes: ['gyro_x', 'gyro_y', 'gyro_z'] }),
      analyzeAllan(rec, { axes: ['acc_x', 'acc_y', 'acc_z'] }),
    ]);
    expect(JSON.stringify(merged)).toBe(JSON.stringify(whole));
    expect(Object.keys(analyzeAllan(rec, { axes: ['acc_z'] }).axes)).toEqual(['acc_z']);
  });

  it('the record notes (stillness) come from the first part; later parts can skip them', () => {
    const rng = createRng(9);
    const n = 20_000;
    const col = (m: number) => Float64Array.from({ length: n }, () => m + 0.01 * rng.normal());
    const accZ = col(9.8);
    for (let i = 10_000; i < 10_300; i++) accZ[i] += 3; // the phone picked up for 3 s mid-record
    const rec: Recording = {
      timeS: Float64Array.from({ length: n }, (_, i) => i / 100),
      accMps2: [col(0), col(0), accZ], gyroDps: [col(0.1), col(0), col(0)],
      steps: [], gaps: [], meta: { sourceFormat: 'simulated' },
    };
    const whole = analyzeAllan(rec);
    const gyroOnly = analyzeAllan(rec, { axes: ['gyro_x', 'gyro_y', 'gyro_z'], recordNotes: false });
    expect(whole.notes.length).toBeGreaterThan(gyroOnly.notes.length); // the movement is noted, and skipped
    const merged = mergeAllanResults([analyzeAllan(rec, { axes: ['acc_x', 'acc_y', 'acc_z'] }), gyroOnly]);
    expect(JSON.stringify(merged)).toBe(JSON.stringify(whole));
  });
});

describe('a part handed only its sensor\'s samples and the stillness report (the app\'s jobs, worker/movable-recording.ts)', () => {
  const rng = createRng(10);
  const col = (n: number, m: number) => Float32Array.from({ length: n }, () => m + 0.01 * rng.normal());
  function record(timeS: Float64Array, native = false): Recording {
    const n = timeS.length;
    const rec: Recording = {
      timeS, accMps2: [col(n, 0), col(n, 0), col(n, 9.8)], gyroDps: [col(n, 0.1), col(n, 0), col(n, 0)],
      steps: [], gaps: [], meta: { sourceFormat: 'simulated' },
    };
    if (native) {
      // each sensor on its own clock: acc 3 ms after the merged stamps, gyro its own samples
      rec.native = { acc: { timeS: timeS.map((t) => t + 0.003), values: rec.accMps2 }, gyro: { timeS: timeS.slice(), values: [col(n, 0.1), col(n, 0), col(n, 0)] } };
    }
    return rec;
  }
  const n = 12_000;
  const clean = Float64Array.from({ length: n }, (_, i) => i / 100);
  // late frames: every 400th frame missing (on the grid, bridged)
  const late = Float64Array.from(Array.from({ length: n }, (_, i) => i).filter((i) => i % 400 !== 7), (i) => i / 100);
  // scattered stamps (±30 % of the period): resampled
  const scattered = Float64Array.from({ length: n }, (_, i) => i / 100 + (i % 2 ? 0.003 : -0.003));
  const profile: CalibrationProfile = {
    format: 'inertial-lab-calibration', version: 1, name: 'p',
    accel: { bias: [0.01, -0.02, 0.03], matrix: [[1.001, 0.002, 0], [0, 0.999, 0.001], [0.003, 0, 1.002]] },
    gyro: { bias: [0.1, 0, -0.1], matrix: [[1.01, 0, 0], [0.001, 0.99, 0], [0, 0.002, 1]] },
  };
  const cases: [string, Recording, CalibrationProfile | undefined][] = [
    ['clean stamps', record(clean), undefined],
    ['late frames', record(late), undefined],
    ['scattered stamps', record(scattered), undefined],
    ['compensated', record(clean), profile],
    ['own clocks', record(clean, true), undefined],
  ];
  for (const [what, rec, calibration] of cases) {
    it(`${what}: each part gives what it gives with the whole record, and the merge the six-axis result`, () => {
      const stillness = detectStillness(rec);
      const whole = analyzeAllan(rec, { calibration });
      const parts = (['acc', 'gyro'] as const).map((sensor) => {
        const axes = AXIS_NAMES.filter((a) => a.startsWith(sensor));
        const slim = movableRecording(rec, [sensor]).rec;
        expect((sensor === 'acc' ? slim.gyroDps : slim.accMps2)[0].length).toBe(0); // the other sensor's samples are not there
        const part = analyzeAllan(slim, { axes, calibration, stillness, recordNotes: sensor === 'acc' });
        expect(JSON.stringify(part)).toBe(JSON.stringify(analyzeAllan(rec, { axes, calibration, recordNotes: sensor === 'acc' })));
        return part;
      });
      // own clocks: each part's notes name its own sensor's clock only, so the app runs those in one job (api-allan.ts)
      if (!rec.native) expect(JSON.stringify(mergeAllanResults(parts))).toBe(JSON.stringify(whole));
      else expect(JSON.stringify(mergeAllanResults(parts).notes)).not.toBe(JSON.stringify(whole.notes));
    });
  }
});
